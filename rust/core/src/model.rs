//! The gait model and its file format (public/models/gait.egm).
