//! Expressions: literals, operators, assignments and updates.

use swf::avm1::types::Action;

use super::place::Target;
use super::{strip_parens, FnGen, FunctionKind, R};
use crate::ast::{BinaryOp, Expr, ExprKind, UnaryOp, UpdateOp};
use crate::codegen::asm::PushValue;
use crate::error::Pos;
use crate::tast::Binding;

impl<'c, 'p> FnGen<'c, 'p> {
    /// Generates `e`; with `want` it leaves exactly one value on the stack, else none.
    pub fn expr(&mut self, e: &Expr, want: bool) -> R {
        match &e.kind {
            ExprKind::Assign { op, target, value } => return self.assign_expr(*op, target, value, want),
            ExprKind::Update { op, prefix, target } => return self.update(*op, *prefix, target, want),
            ExprKind::Call(callee, args) => return self.call(callee, args, e.pos, want),
            ExprKind::Paren(inner) => return self.expr(inner, want),
            ExprKind::Sequence(items) => return self.sequence(items, want),
            _ => {}
        }
        self.value(e)?;
        if !want {
            self.op(Action::Pop);
        }
        Ok(())
    }

    fn sequence(&mut self, items: &[Expr], want: bool) -> R {
        for (i, item) in items.iter().enumerate() {
            self.expr(item, want && i + 1 == items.len())?;
        }
        if items.is_empty() && want {
            self.asm.push_one(PushValue::Undefined);
        }
        Ok(())
    }

    /// Pushes the value of an expression.
    fn value(&mut self, e: &Expr) -> R {
        match &e.kind {
            ExprKind::Int(n) => self.push_int(*n),
            ExprKind::Float(f) => self.asm.push_one(PushValue::Double(*f)),
            ExprKind::String(s) => self.push_str(s),
            ExprKind::Bool(b) => self.asm.push_one(PushValue::Bool(*b)),
            ExprKind::Null => self.asm.push_one(PushValue::Null),
            ExprKind::Undefined => self.asm.push_one(PushValue::Undefined),
            ExprKind::This => self.push_this(),
            ExprKind::Super => self.push_super(e.pos)?,
            ExprKind::Ident(_) | ExprKind::Field(..) | ExprKind::Index(..) => {
                if let Some(Binding::Class(path)) = self.binding(e.id) {
                    let path = path.clone();
                    self.push_class(&path, self.package_hidden(e.id));
                } else {
                    let target = self.target(e)?;
                    self.get(&target)?;
                }
            }
            ExprKind::New(callee, args) => self.new_expr(callee, args)?,
            ExprKind::Unary(op, operand) => self.unary(*op, operand, e.pos)?,
            ExprKind::Binary(op, a, b) => self.binary(*op, a, b, e.pos)?,
            ExprKind::Conditional(c, a, b) => {
                let then_label = self.asm.new_label();
                let end = self.asm.new_label();
                self.expr(c, true)?;
                self.asm.jump_if(then_label);
                self.expr(b, true)?;
                self.asm.jump(end);
                self.asm.place(then_label);
                self.expr(a, true)?;
                self.asm.place(end);
            }
            ExprKind::Array(items) => {
                for item in items.iter().rev() {
                    self.expr(item, true)?;
                }
                self.push_int(items.len() as i32);
                self.op(Action::InitArray);
            }
            ExprKind::Object(fields) => {
                for (key, value) in fields {
                    self.push_str(key);
                    self.expr(value, true)?;
                }
                self.push_int(fields.len() as i32);
                self.op(Action::InitObject);
            }
            ExprKind::Function(function) => {
                let code = self.function_code(function, FunctionKind::Closure, "")?;
                self.asm.function(code);
            }
            ExprKind::Assign { .. } | ExprKind::Update { .. } | ExprKind::Call(..) | ExprKind::Paren(_) | ExprKind::Sequence(_) => {
                self.expr(e, true)?
            }
        }
        Ok(())
    }

    fn assign_expr(&mut self, op: Option<BinaryOp>, target: &Expr, value: &Expr, want: bool) -> R {
        let place = self.target(target)?;
        match op {
            None => self.assign(&place, want, |g| g.expr(value, true)),
            // As MTASC (`OpAssignOp`): the target's object and key are evaluated again to
            // read the old value, so their side effects happen twice.
            Some(op) => self.assign(&place, want, |g| {
                g.get(&place)?;
                g.expr(value, true)?;
                g.binary_action(op, target.pos)
            }),
        }
    }

    /// As MTASC (`EUnop`): the target's object and key are evaluated for the store, again
    /// to read the old value, and once more first for the value of a postfix update.
    fn update(&mut self, op: UpdateOp, prefix: bool, target: &Expr, want: bool) -> R {
        let place = self.target(target)?;
        let step = if op == UpdateOp::Increment { Action::Increment } else { Action::Decrement };
        // As MTASC: `super.x++` as a value is what the superclass's setter returns (the
        // value read back through `this`), the old value left under it, never used.
        let super_postfix = want && !prefix && matches!(place, Target::SuperAccessor(_));
        if want && !prefix {
            // The old value, as read (MTASC does not convert it: `s++ + 1` on the string
            // "5" is "51"), stays under the update.
            self.get(&place)?;
        }
        self.assign(&place, (want && prefix) || super_postfix, |g| {
            g.get(&place)?;
            g.op(step);
            Ok(())
        })
    }

    // ----- operators -----

    fn unary(&mut self, op: UnaryOp, operand: &Expr, pos: Pos) -> R {
        match op {
            UnaryOp::Neg => match &operand.kind {
                ExprKind::Int(n) if *n != i32::MIN && *n != 0 => self.push_int(-n),
                ExprKind::Int(0) => self.asm.push_one(PushValue::Double(-0.0)),
                ExprKind::Float(f) => self.asm.push_one(PushValue::Double(-f)),
                _ => {
                    self.push_int(0);
                    self.expr(operand, true)?;
                    self.op(Action::Subtract);
                }
            },
            UnaryOp::Plus | UnaryOp::Not | UnaryOp::TypeOf => {
                self.expr(operand, true)?;
                self.op(match op {
                    UnaryOp::Plus => Action::ToNumber,
                    UnaryOp::Not => Action::Not,
                    _ => Action::TypeOf,
                });
            }
            UnaryOp::BitNot => {
                self.expr(operand, true)?;
                self.push_int(-1);
                self.op(Action::BitXor);
            }
            UnaryOp::Void => {
                self.expr(operand, false)?;
                self.asm.push_one(PushValue::Undefined);
            }
            UnaryOp::Delete => self.delete(operand, pos)?,
        }
        Ok(())
    }

    fn delete(&mut self, operand: &Expr, pos: Pos) -> R {
        let inner = strip_parens(operand);
        match &inner.kind {
            ExprKind::Ident(_) | ExprKind::Field(..) | ExprKind::Index(..) => match self.target(inner)? {
                // A register is no property: nothing is deleted.
                Target::Register(_) => self.asm.push_one(PushValue::Bool(false)),
                target @ (Target::Variable(_) | Target::Property(..)) => self.act_on(&target, pos, Action::Delete2, Action::Delete)?,
                Target::SuperAccessor(name) => {
                    self.push_super(pos)?;
                    self.push_str(&name);
                    self.op(Action::Delete);
                }
            },
            _ => {
                self.expr(inner, false)?;
                self.asm.push_one(PushValue::Bool(true));
            }
        }
        Ok(())
    }

    fn binary(&mut self, op: BinaryOp, a: &Expr, b: &Expr, pos: Pos) -> R {
        match op {
            BinaryOp::And | BinaryOp::Or => {
                let end = self.asm.new_label();
                self.expr(a, true)?;
                self.op(Action::PushDuplicate);
                if op == BinaryOp::And {
                    self.op(Action::Not);
                }
                self.asm.jump_if(end);
                self.op(Action::Pop);
                self.expr(b, true)?;
                self.asm.place(end);
                Ok(())
            }
            _ => {
                self.expr(a, true)?;
                self.expr(b, true)?;
                self.binary_action(op, pos)
            }
        }
    }

    /// The actions of a binary operator whose operands are on the stack.
    fn binary_action(&mut self, op: BinaryOp, pos: Pos) -> R {
        let (action, negate) = match op {
            BinaryOp::Add => (Action::Add2, false),
            BinaryOp::Sub => (Action::Subtract, false),
            BinaryOp::Mul => (Action::Multiply, false),
            BinaryOp::Div => (Action::Divide, false),
            BinaryOp::Mod => (Action::Modulo, false),
            BinaryOp::Shl => (Action::BitLShift, false),
            BinaryOp::Shr => (Action::BitRShift, false),
            BinaryOp::UShr => (Action::BitURShift, false),
            BinaryOp::BitAnd => (Action::BitAnd, false),
            BinaryOp::BitOr => (Action::BitOr, false),
            BinaryOp::BitXor => (Action::BitXor, false),
            BinaryOp::Eq => (Action::Equals2, false),
            BinaryOp::NotEq => (Action::Equals2, true),
            BinaryOp::StrictEq => (Action::StrictEquals, false),
            BinaryOp::StrictNotEq => (Action::StrictEquals, true),
            BinaryOp::Lt => (Action::Less2, false),
            BinaryOp::GtEq => (Action::Less2, true),
            BinaryOp::Gt => (Action::Greater, false),
            BinaryOp::LtEq => (Action::Greater, true),
            BinaryOp::InstanceOf => (Action::InstanceOf, false),
            BinaryOp::And | BinaryOp::Or | BinaryOp::In => {
                return Err(self.error(pos, "This operator is not supported by Flash 8"));
            }
        };
        self.op(action);
        if negate {
            self.op(Action::Not);
        }
        Ok(())
    }
}
