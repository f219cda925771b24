//! Frame code (`-timeline`, the rules in `timeline.rs`) to one DoAction block a frame: its
//! own constant pool, then the frame's actions (see `FnGen::frame_actions`). Functions in
//! it are compiled as a class's are (DefineFunction2 with locals in registers from SWF 7,
//! DefineFunction with named locals at SWF 6), as the Flash 8 IDE compiled them.

use super::asm::Assembler;
use super::func::FnGen;
use super::pool::ConstantPool;
use super::{BlockCtx, CodegenOptions};
use crate::ast::{Block, Function};
use crate::error::{Diagnostic, Phase, SourceMap};
use crate::swfgen::FrameScript;
use crate::tast::TypedFrame;

pub fn generate_frames(frames: &[TypedFrame], sources: &SourceMap, opts: &CodegenOptions) -> Result<Vec<FrameScript>, Diagnostic> {
    frames.iter().map(|frame| frame_script(frame, sources, opts)).collect()
}

fn frame_script(frame: &TypedFrame, sources: &SourceMap, opts: &CodegenOptions) -> Result<FrameScript, Diagnostic> {
    if let Some(&(pos, byte)) = frame.code.bad_escapes.first() {
        return Err(Diagnostic::error(Phase::Syntax, pos, crate::lexer::invalid_character(byte)));
    }
    let body = Function {
        name: None,
        params: Vec::new(),
        ret: None,
        body: Some(Block { stmts: frame.code.stmts.clone(), pos: frame.code.pos }),
        pos: frame.code.pos,
    };
    let mut ctx = BlockCtx { pool: ConstantPool::new(), opts, sources, class: &frame.names };
    let mut gen = FnGen::top_level(&mut ctx);
    gen.frame_actions(&body)?;
    let asm: Assembler = std::mem::take(&mut gen.asm);
    // No size limit but the jumps' (the IDE had none for a frame's script).
    let code = asm.finish(true).map_err(|_| Diagnostic::plain(format!("Frame {} excess 32K bytecode limit for a jump, please split it", frame.frame)))?;
    let mut actions = ctx.pool.action_bytes();
    actions.extend_from_slice(&code);
    Ok(FrameScript { frame: frame.frame, actions })
}
