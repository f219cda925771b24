//! Typing frame code (`-timeline`; the rules are listed in `timeline.rs`). The frame is
//! typed as a function of its own inside an empty dynamic class standing for the
//! timeline, which is never generated: its `var`s are the frame's, a function statement is
//! declared before the first statement, and a name found nowhere is left unbound, to be
//! looked up by name when the frame runs.

use std::sync::Arc;

use super::scope::FnScope;
use super::types::ClassId;
use super::{Typer, R};
use crate::ast::{ClassDecl, FrameCode, Module, TypePath};
use crate::error::SourceFile;
use crate::parser;
use crate::tast::TypedFrame;
use crate::timeline::FrameSource;

/// A typed frame before its names are handed over: its number, its code, its class.
pub(super) struct FrameTyped {
    frame: u16,
    code: Arc<FrameCode>,
    names: ClassId,
}

impl<'a> Typer<'a> {
    pub(super) fn type_frame(&mut self, source: &FrameSource) -> R<FrameTyped> {
        let file = self.sources.add(SourceFile::new(source.path.clone(), source.text.clone()));
        let (parsed, warnings) = parser::parse_frame(file, &self.sources.get(file).text);
        self.warnings.extend(warnings);
        let code = Arc::new(parsed?);
        self.note_verbose(|| format!("Parsed {}", source.path));
        let names = self.define_class(file, timeline_module(source.frame, &code))?;
        let saved = std::mem::replace(&mut self.current, names);
        self.scopes.push(FnScope { in_frame: true, ..FnScope::new(false, true, false) });
        let result = self.hoist_functions(&code.stmts).and_then(|()| self.type_stmts(&code.stmts));
        let scope = self.scopes.pop().expect("pushed above");
        self.current = saved;
        result?;
        // Every name of the frame is the timeline's, never a register.
        let class = self.classes.get_mut(names);
        let frame_scope = scope.facts.finish(false, false, false, &mut class.package_hidden);
        class.functions.insert(code.pos, frame_scope);
        Ok(FrameTyped { frame: source.frame, code, names })
    }

    pub(super) fn typed_frames(&mut self, frames: Vec<FrameTyped>) -> Vec<TypedFrame> {
        frames.into_iter().map(|f| TypedFrame { frame: f.frame, code: f.code, names: self.typed_class(f.names) }).collect()
    }
}

/// The class standing for the timeline a frame's code runs on: dynamic, with the frame's
/// imports, and intrinsic, so that no code is generated for it. Its name can't be written
/// in AS2, so no source name meets it.
fn timeline_module(frame: u16, code: &FrameCode) -> Module {
    let class = ClassDecl {
        path: TypePath::simple(&format!("frame {frame}")),
        is_interface: false,
        is_intrinsic: true,
        is_dynamic: true,
        extends: Vec::new(),
        implements: Vec::new(),
        members: Vec::new(),
        pos: code.pos,
        name_pos: code.pos,
        body_pos: code.pos,
    };
    Module { imports: code.imports.clone(), class, more_classes: Vec::new(), bad_escapes: Vec::new(), warnings: Vec::new() }
}

