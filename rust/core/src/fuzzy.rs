//! The paper's fuzzy evaluation function (equations 6-9): triangular memberships, max-min inference.
