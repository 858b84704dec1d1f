//! `eigengait`: the command-line tool over `eigengait-core`.
fn main() {
    println!("eigengait");
}
