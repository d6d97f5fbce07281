//! Rebuilds the binary when the console's files under `static/` change: they are embedded in it
//! (server/api/assets.rs), and a new file would otherwise not be noticed.

fn main() {
    println!("cargo:rerun-if-changed=static");
}
