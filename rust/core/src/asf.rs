//! ASF skeleton and AMC motion reading (CMU's original Acclaim format) into a SourceMotion.
