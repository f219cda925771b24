//! `break`/`continue` leaving Try/With blocks: Ruffle runs a block's body on its own, so a
//! jump past its end only ends the block. Such exits set an exit code, jump to the end of
//! the block's body, and are dispatched right after the block.

use super::super_accessors::{block_index, body_of, compile_sources};

/// The listing of `Main.run` for a body at SWF `version`.
fn run_body(body: &str, version: u8) -> Vec<String> {
    let main = format!("class Main {{ static function main(mc:MovieClip):Void {{ }} static function run():Void {{ {body} }} }}");
    let generated = compile_sources(&[("Main.as", &main)], version);
    body_of(&generated, block_index(&generated, "Main"), "run")
}

fn position(lines: &[String], wanted: &str) -> usize {
    lines.iter().position(|l| l == wanted).unwrap_or_else(|| panic!("no `{wanted}` in {lines:#?}"))
}

#[test]
fn break_in_try_sets_a_code_and_is_dispatched_after_the_try() {
    let lines = run_body("for (var i:Number = 0; i < 3; i++) { try { if (i == 1) break; } finally { trace(i); } }", 8);
    let try_at = lines.iter().position(|l| l.starts_with("Try(")).expect("a Try");
    // After the Try: the code (1, in the function's own register 2) is tested, cleared and the
    // loop left; the If skips push 0 (8 bytes), store (4), Pop (1) and the jump (5).
    let dispatch: Vec<&str> = lines[try_at + 1..try_at + 9].iter().map(String::as_str).collect();
    assert_eq!(dispatch, ["push r2, 1", "StrictEquals", "Not", "if 18", "push 0", "store r2", "Pop", dispatch[7]]);
    assert!(dispatch[7].starts_with("jump "), "{dispatch:?}");
    // The try body ends: push 1, store r2, Pop, jump over the last jump to the body's end
    // (where the finally starts), then the normal completion's own jump there.
    let try_line = &lines[try_at];
    let tail = "135, 1, 0, 2, 23, 153, 2, 0, 5, 0, 153, 2, 0, 0, 0], catch_body: None";
    assert!(try_line.contains(&format!("150, 5, 0, 7, 1, 0, 0, 0, {tail}")), "{try_line}");
}

#[test]
fn a_loop_inside_the_try_needs_no_dispatch() {
    let lines = run_body("try { for (var i:Number = 0; i < 3; i++) { if (i == 1) break; continue; } } finally { trace(1); }", 8);
    assert!(!lines.iter().any(|l| l == "StrictEquals"), "{lines:#?}");
}

#[test]
fn nested_with_blocks_pass_the_exit_on_at_swf6_through_a_hidden_local() {
    let lines = run_body("var o:Object = {}; while (true) { with (o) { with (o) { break; } } }", 6);
    let withs: Vec<usize> = lines.iter().enumerate().filter(|(_, l)| l.starts_with("With(")).map(|(i, _)| i).collect();
    assert_eq!(withs.len(), 1, "the inner With is inside the outer one's actions: {lines:#?}");
    // Outermost dispatch: the code read from `#e`, then cleared before leaving the loop.
    let after = withs[0] + 1;
    assert_eq!(lines[after], "push '#e'");
    assert_eq!(lines[after + 1], "GetVariable");
    assert_eq!(lines[after + 2], "push 1");
    assert_eq!(lines[after + 3], "StrictEquals");
    let clear = position(&lines, "push '#e', 0");
    assert_eq!(lines[clear + 1], "DefineLocal");
}
