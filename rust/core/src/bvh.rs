//! BVH reading and writing (the CMU MotionBuilder-friendly conversion and our own output).
