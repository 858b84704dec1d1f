//! The canonical skeleton, retargeting a SourceMotion onto it, and forward kinematics.
