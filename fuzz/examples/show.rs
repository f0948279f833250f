//! Prints a fuzz input as its target reads it: `show TARGET FILE`.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&args[2]).expect("a readable file");
    let text = casteljau_fuzz::describe(&args[1], &data);
    println!("{text}");
}
