//! The paper's genetic algorithm (equations 10-13) with the choices the paper leaves open.
