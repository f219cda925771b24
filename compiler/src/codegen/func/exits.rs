//! Block exits: `break` and `continue`, and leaving Try/With blocks through an exit code.

use swf::avm1::types::Action;

use super::{FnGen, R, EXIT_CODE};
use crate::codegen::asm::Label;
use crate::error::Pos;

/// Where the exit code of a `break`/`continue` crossing Try/With blocks is kept.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum ExitSlot {
    Register(u8),
    Variable,
}

/// A `break`/`continue` leaving Try/With blocks: its code, where it finally goes, and how
/// many blocks are open there.
#[derive(Clone, Copy, PartialEq)]
pub(super) struct BlockExit {
    code: i32,
    target: Label,
    blocks_open: usize,
}

/// An open Try or With block. Ruffle runs its bodies as blocks of their own, where a jump
/// past the end only ends the block, so exits jump to `exit_label` (the end of the body
/// being compiled) and are dispatched again right after the block.
pub(super) struct OpenBlock {
    exit_label: Label,
    exits: Vec<BlockExit>,
}

impl<'c, 'p> FnGen<'c, 'p> {
    pub(super) fn break_stmt(&mut self, pos: Pos) -> R {
        let Some(flow) = self.flows.last_mut() else {
            return Err(self.error(pos, "break outside a loop or switch"));
        };
        flow.broken = true;
        let (label, blocks_open) = (flow.break_label, flow.blocks_open);
        self.jump_out(label, blocks_open);
        Ok(())
    }

    pub(super) fn continue_stmt(&mut self, pos: Pos) -> R {
        // The innermost loop is continued: no for-in lies between, so nothing is left to pop.
        match self.flows.iter().rev().find_map(|f| f.continue_label.map(|label| (label, f.blocks_open))) {
            Some((label, blocks_open)) => {
                self.jump_out(label, blocks_open);
                Ok(())
            }
            None => Err(self.error(pos, "continue outside a loop")),
        }
    }

    /// Jumps to `target`, where `blocks_open` Try/With blocks are open: directly when no
    /// more are open here, else through the exit code and the end of the innermost block.
    fn jump_out(&mut self, target: Label, blocks_open: usize) {
        if self.blocks.len() <= blocks_open {
            self.asm.jump(target);
            return;
        }
        let code = self.exit_code(target);
        self.set_exit_slot(code);
        let exit = BlockExit { code, target, blocks_open };
        let innermost = self.blocks.last_mut().expect("a block is open");
        if !innermost.exits.contains(&exit) {
            innermost.exits.push(exit);
        }
        let exit_label = innermost.exit_label;
        self.asm.jump(exit_label);
    }

    fn exit_code(&mut self, target: Label) -> i32 {
        let index = match self.exit_targets.iter().position(|t| *t == target) {
            Some(index) => index,
            None => {
                self.exit_targets.push(target);
                self.exit_targets.len() - 1
            }
        };
        index as i32 + 1
    }

    /// A register of the function's own (never shared with temporaries, so it holds no
    /// stale value), or at SWF 6 and at top level a hidden local.
    fn exit_slot(&mut self) -> ExitSlot {
        if let Some(slot) = self.exit_slot {
            return slot;
        }
        let slot = if self.in_function && !self.named_functions() && self.next_register < 255 {
            let r = self.next_register;
            self.next_register += 1;
            self.max_register = self.max_register.max(r);
            ExitSlot::Register(r)
        } else {
            ExitSlot::Variable
        };
        self.exit_slot = Some(slot);
        slot
    }

    fn set_exit_slot(&mut self, code: i32) {
        match self.exit_slot() {
            ExitSlot::Register(r) => {
                self.push_int(code);
                self.asm.store_register(r);
                self.op(Action::Pop);
            }
            ExitSlot::Variable => {
                self.push_str(EXIT_CODE);
                self.push_int(code);
                self.op(Action::DefineLocal);
            }
        }
    }

    /// Pushes whether the exit code is `code`.
    fn test_exit_slot(&mut self, code: i32) {
        match self.exit_slot() {
            ExitSlot::Register(r) => self.push_register(r),
            ExitSlot::Variable => self.get_variable(EXIT_CODE),
        }
        self.push_int(code);
        self.op(Action::StrictEquals);
    }

    pub(super) fn open_block(&mut self, exit_label: Label) {
        self.blocks.push(OpenBlock { exit_label, exits: Vec::new() });
    }

    /// Exits from the body compiled next (a catch or finally body) end it at `exit_label`.
    pub(super) fn set_block_exit(&mut self, exit_label: Label) {
        self.blocks.last_mut().expect("a block is open").exit_label = exit_label;
    }

    /// Right after a Try/With action: every exit taken inside it goes on, to its target
    /// (clearing the code, so that normal completion later takes no exit) or to the end of
    /// the enclosing block. Nothing is emitted when no exit was taken.
    pub(super) fn close_block(&mut self) {
        let block = self.blocks.pop().expect("a block is open");
        for exit in block.exits {
            if exit.blocks_open == self.blocks.len() {
                let skip = self.asm.new_label();
                self.test_exit_slot(exit.code);
                self.op(Action::Not);
                self.asm.jump_if(skip);
                self.set_exit_slot(0);
                self.asm.jump(exit.target);
                self.asm.place(skip);
            } else {
                self.test_exit_slot(exit.code);
                let enclosing = self.blocks.last_mut().expect("the exit's blocks are open");
                if !enclosing.exits.contains(&exit) {
                    enclosing.exits.push(exit);
                }
                let exit_label = enclosing.exit_label;
                self.asm.jump_if(exit_label);
            }
        }
    }
}
