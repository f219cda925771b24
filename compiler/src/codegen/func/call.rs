//! Calls: functions and methods, `super`, casts, `new`, and the built-ins MTASC compiles to actions.

use swf::avm1::types::{Action, GetUrl2, SendVarsMethod};

use super::place::{class_target, Target};
use super::{strip_parens, FnGen, R};
use crate::ast::{Expr, ExprKind, TypePath};
use crate::codegen::asm::PushValue;
use crate::error::{Diagnostic, Pos};
use crate::options::TraceMode;
use crate::tast::{Binding, Builtin};

/// Flash Lite's FSCommand2 action, which the `swf` crate does not name.
const FS_COMMAND2: u8 = 0x2D;

impl<'c, 'p> FnGen<'c, 'p> {
    fn push_args(&mut self, args: &[Expr]) -> R {
        for arg in args.iter().rev() {
            self.expr(arg, true)?;
        }
        self.push_int(args.len() as i32);
        Ok(())
    }

    pub(super) fn call(&mut self, callee: &Expr, args: &[Expr], pos: Pos, want: bool) -> R {
        let callee = strip_parens(callee);
        if let Some(done) = self.special_call(callee, args, pos, want)? {
            return Ok(done);
        }
        match &callee.kind {
            ExprKind::Super => return self.super_call(args, pos, want),
            ExprKind::Field(object, name) if matches!(object.kind, ExprKind::Super) && self.named_super => {
                self.super_method_call_named(name, args)?;
            }
            ExprKind::Field(object, name) if matches!(object.kind, ExprKind::Super) => {
                self.push_args(args)?;
                self.push_super(pos)?;
                self.push_str(name);
                self.op(Action::CallMethod);
            }
            _ if matches!(self.binding(callee.id), Some(Binding::Class(_))) && args.len() == 1 => {
                let Some(Binding::Class(path)) = self.binding(callee.id).cloned() else { unreachable!() };
                self.cast(&path, self.package_hidden(callee.id), &args[0])?;
            }
            ExprKind::Ident(_) | ExprKind::Field(..) | ExprKind::Index(..) => {
                let target = match self.binding(callee.id) {
                    Some(Binding::Class(path)) => class_target(path, self.package_hidden(callee.id)),
                    _ => self.target(callee)?,
                };
                self.push_args(args)?;
                self.act_on(&target, pos, Action::CallFunction, Action::CallMethod)?;
            }
            _ => {
                self.push_args(args)?;
                self.expr(callee, true)?;
                self.asm.push_one(PushValue::Undefined);
                self.op(Action::CallMethod);
            }
        }
        if !want {
            self.op(Action::Pop);
        }
        Ok(())
    }

    /// `super(args)`: the superclass constructor called on `this`.
    pub(super) fn super_call(&mut self, args: &[Expr], pos: Pos, want: bool) -> R {
        if self.named_super {
            // SWF 6: C.prototype.__constructor__.call(this, args...)
            self.push_args_then_this(args)?;
            self.push_own_class_member("__constructor__");
            self.push_str("call");
            self.op(Action::CallMethod);
            if !want {
                self.op(Action::Pop);
            }
            return Ok(());
        }
        self.push_args(args)?;
        self.push_super(pos)?;
        self.asm.push_one(PushValue::Undefined);
        self.op(Action::CallMethod);
        if !want {
            self.op(Action::Pop);
        }
        Ok(())
    }

    /// SWF 6: `super.name(args)` as C.prototype.__proto__.name.call(this, args...).
    fn super_method_call_named(&mut self, name: &str, args: &[Expr]) -> R {
        self.push_args_then_this(args)?;
        self.push_own_class_member("__proto__");
        self.push_str(name);
        self.op(Action::GetMember);
        self.push_str("call");
        self.op(Action::CallMethod);
        Ok(())
    }

    /// The arguments of `f.call(this, args...)`: the args reversed, `this`, their count.
    fn push_args_then_this(&mut self, args: &[Expr]) -> R {
        for arg in args.iter().rev() {
            self.expr(arg, true)?;
        }
        self.push_this();
        self.push_int(args.len() as i32 + 1);
        Ok(())
    }

    /// `Type(value)`: conversions for the primitive types, CastOp for classes.
    fn cast(&mut self, path: &TypePath, hidden: bool, value: &Expr) -> R {
        let primitive = if path.package.is_empty() { Some(path.name.as_str()) } else { None };
        match primitive {
            Some("String") => {
                self.expr(value, true)?;
                self.op(Action::ToString);
            }
            Some("Number") => {
                self.expr(value, true)?;
                self.op(Action::ToNumber);
            }
            Some("Boolean") => {
                self.expr(value, true)?;
                self.op(Action::Not);
                self.op(Action::Not);
            }
            // Flash 6 has no CastOp: the value passes unchanged.
            _ if self.ctx.opts.version <= 6 => self.expr(value, true)?,
            _ => {
                self.push_class(path, hidden);
                self.expr(value, true)?;
                self.op(Action::CastOp);
            }
        }
        Ok(())
    }

    pub(super) fn new_expr(&mut self, callee: &Expr, args: &[Expr]) -> R {
        let callee = strip_parens(callee);
        let target = match (&callee.kind, self.binding(callee.id)) {
            (_, Some(Binding::Class(path))) => Some(class_target(path, self.package_hidden(callee.id))),
            (ExprKind::Ident(_) | ExprKind::Field(..) | ExprKind::Index(..), _) => Some(self.target(callee)?),
            _ => None,
        };
        self.push_args(args)?;
        match target {
            Some(target) => self.act_on(&target, callee.pos, Action::NewObject, Action::NewMethod),
            None => {
                self.expr(callee, true)?;
                self.asm.push_one(PushValue::Undefined);
                self.op(Action::NewMethod);
                Ok(())
            }
        }
    }

    /// Calls, constructs or deletes what `target` designates: by name (`by_name`), or as
    /// a member of its object (`as_member`); a register's or `super.name`'s value (`new
    /// super.name()` constructs the getter's value) as a member of no object.
    pub(super) fn act_on(&mut self, target: &Target, pos: Pos, by_name: Action<'static>, as_member: Action<'static>) -> R {
        match target {
            Target::Variable(name) => {
                self.push_str(name);
                self.op(by_name);
            }
            Target::Property(object, key) => {
                self.push_object(object, pos)?;
                self.push_key(key)?;
                self.op(as_member);
            }
            Target::Register(_) | Target::SuperAccessor(_) => {
                self.get(target)?;
                self.asm.push_one(PushValue::Undefined);
                self.op(as_member);
            }
        }
        Ok(())
    }

    /// The top-level functions MTASC compiles to dedicated actions, where the typer bound
    /// the callee to one. `Some(())` when handled.
    fn special_call(&mut self, callee: &Expr, args: &[Expr], pos: Pos, want: bool) -> Result<Option<()>, Diagnostic> {
        let Some(&Binding::Builtin(builtin)) = self.binding(callee.id) else { return Ok(None) };
        let one = |g: &mut Self, action: Action<'static>| -> R {
            g.expr(&args[0], true)?;
            g.op(action);
            Ok(())
        };
        let leaves_value = match builtin {
            Builtin::Trace => return self.trace(args, pos, want).map(Some),
            Builtin::TypeOf => one(self, Action::TypeOf).map(|_| true)?,
            Builtin::Chr => one(self, Action::AsciiToChar).map(|_| true)?,
            Builtin::Ord => one(self, Action::CharToAscii).map(|_| true)?,
            Builtin::Int => one(self, Action::ToInteger).map(|_| true)?,
            Builtin::String => one(self, Action::ToString).map(|_| true)?,
            Builtin::Random => one(self, Action::RandomNumber).map(|_| true)?,
            Builtin::Eval => one(self, Action::GetVariable).map(|_| true)?,
            Builtin::TargetPath => one(self, Action::TargetPath).map(|_| true)?,
            Builtin::GetTimer => {
                self.op(Action::GetTime);
                true
            }
            Builtin::GetVersion => {
                self.get_variable("/:$version");
                true
            }
            Builtin::StopAllSounds => {
                self.op(Action::StopSounds);
                false
            }
            Builtin::InstanceOf => {
                self.expr(&args[0], true)?;
                self.expr(&args[1], true)?;
                self.op(Action::InstanceOf);
                true
            }
            Builtin::FsCommand => {
                self.push_str("FSCommand:");
                self.expr(&args[0], true)?;
                self.op(Action::StringAdd);
                match args.get(1) {
                    Some(arg) => self.expr(arg, true)?,
                    None => self.push_str(""),
                }
                self.op(Action::GetUrl2(GetUrl2::for_get_url(SendVarsMethod::None)));
                false
            }
            Builtin::Print => {
                let target = match &strip_parens(&args[1]).kind {
                    ExprKind::String(b) if b == "bmovie" => "print:",
                    ExprKind::String(b) if b == "bframe" => "print:#bframe",
                    ExprKind::String(b) if b == "bmax" => "print:#bmax",
                    _ => return Err(self.error(args[1].pos, "print parameter should be either bmovie, bframe or bmax")),
                };
                self.push_str(target);
                self.expr(&args[0], true)?;
                self.op(Action::GetUrl2(GetUrl2::for_get_url(SendVarsMethod::None)));
                false
            }
            Builtin::FsCommand2 => {
                self.push_args(args)?;
                self.asm.raw(FS_COMMAND2, Vec::new());
                if !want {
                    // As MTASC, which counts the arguments and their count as still on the
                    // stack: one Pop each, besides the result's.
                    for _ in 0..args.len() + 1 {
                        self.op(Action::Pop);
                    }
                    return Ok(Some(()));
                }
                true
            }
            Builtin::GetUrl | Builtin::LoadMovie | Builtin::LoadVariables => {
                self.get_url(builtin, args, pos)?;
                false
            }
        };
        match (leaves_value, want) {
            (true, false) => self.op(Action::Pop),
            (false, true) => self.asm.push_one(PushValue::Undefined),
            _ => {}
        }
        Ok(Some(()))
    }

    fn get_url(&mut self, builtin: Builtin, args: &[Expr], pos: Pos) -> R {
        match args {
            [url] if builtin == Builtin::GetUrl => {
                self.expr(url, true)?;
                self.push_str("_self");
            }
            [url, target, ..] => {
                self.expr(url, true)?;
                self.expr(target, true)?;
            }
            _ => return Err(self.error(pos, "Malformed expression")),
        }
        let method = match args.get(2).map(|a| &strip_parens(a).kind) {
            None => SendVarsMethod::None,
            Some(ExprKind::String(m)) if m.eq_ignore_ascii_case("GET") => SendVarsMethod::Get,
            Some(ExprKind::String(m)) if m.eq_ignore_ascii_case("POST") => SendVarsMethod::Post,
            Some(_) => return Err(self.error(pos, "Malformed expression")),
        };
        match builtin {
            Builtin::LoadMovie => self.op(Action::GetUrl2(GetUrl2::for_load_movie(method))),
            // As MTASC, into a clip target: the load-movie flags with the load-variables bit
            // (0x80), a combination the `swf` crate has no constructor for.
            Builtin::LoadVariables => {
                let mut bytes = Vec::new();
                swf::avm1::write::Writer::new(&mut bytes, 8)
                    .write_action(&Action::GetUrl2(GetUrl2::for_load_movie(method)))
                    .map_err(|_| self.error(pos, "Malformed expression"))?;
                let (opcode, flags) = (bytes[0], bytes[3]);
                self.asm.raw(opcode, vec![flags | 0x80]);
            }
            _ => self.op(Action::GetUrl2(GetUrl2::for_get_url(method))),
        }
        Ok(())
    }

    /// `trace(x)`: the Trace action, nothing with `-trace no`, or a call to the `-trace`
    /// function with the class, method, file and line appended.
    fn trace(&mut self, args: &[Expr], pos: Pos, want: bool) -> R {
        match self.ctx.opts.trace.clone() {
            TraceMode::Removed => {}
            TraceMode::Action => {
                let [arg] = args else { return Err(self.error(pos, "Malformed expression")) };
                self.expr(arg, true)?;
                self.op(Action::Trace);
            }
            TraceMode::Function(function) => {
                let (file, line) = self.ctx.file_and_line(pos);
                let place = format!("{}::{}", self.ctx.class.path.dotted(), self.method_name);
                self.push_int(line as i32);
                self.push_str(&file);
                self.push_str(&place);
                for arg in args.iter().rev() {
                    self.expr(arg, true)?;
                }
                self.push_int(args.len() as i32 + 3);
                let mut parts: Vec<String> = function.split('.').map(str::to_string).collect();
                let last = parts.pop().unwrap_or_default();
                if parts.is_empty() {
                    self.push_str(&last);
                    self.op(Action::CallFunction);
                } else {
                    let name = parts.pop().unwrap_or_default();
                    let hidden = parts.first().is_some_and(|root| self.is_variable_local(root));
                    self.push_class(&TypePath { package: parts, name }, hidden);
                    self.push_str(&last);
                    self.op(Action::CallMethod);
                }
                self.op(Action::Pop);
            }
        }
        if want {
            self.asm.push_one(PushValue::Undefined);
        }
        Ok(())
    }
}
