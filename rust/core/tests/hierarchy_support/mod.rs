//! Generated BVH hierarchies of any size, shared by tests/bounds.rs and examples/deep_bvh.rs.

/// A one-frame BVH whose `n` joints nest (`deep`) or hang side by side off the root; each
/// joint header takes 4 lines (5 side by side), the first at line 6.
pub fn hierarchy(n: usize, deep: bool) -> String {
    let mut s = String::from("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n");
    for i in 0..n {
        s.push_str(&format!("JOINT J{i}\n{{\nOFFSET 0 1 0\nCHANNELS 0\n"));
        if !deep {
            s.push_str("}\n");
        }
    }
    if deep {
        s.push_str(&"}\n".repeat(n));
    }
    s + "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0\n"
}
