//! A small AVM1 assembler: a list of actions with symbolic labels, laid out to bytes
//! through the `swf` crate's action writer once every size is known.
//!
//! Jumps, `If`, `With` and `Try` refer to labels; their byte offsets are resolved after
//! layout. Function bodies are assembled on their own first and embedded as bytes in
//! their `DefineFunction2` (no jump crosses a function boundary), while `With` and `Try`
//! bodies stay inline so that `break` and `continue` may leave them.

use std::num::NonZeroU8;

use swf::avm1::types::{
    Action, DefineFunction, DefineFunction2, FunctionFlags, FunctionParam, Jump, Push, StoreRegister, Try, TryFlags, Unknown, Value,
    With,
};
use swf::avm1::write::Writer;
use swf::SwfStr;

/// A position in the code, placed with [`Assembler::place`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Label(u32);

/// A value pushed by `Push`, owning its string.
#[derive(Clone, Debug, PartialEq)]
pub enum PushValue {
    Undefined,
    Null,
    Bool(bool),
    Int(i32),
    Double(f64),
    Str(String),
    Register(u8),
    Pool(u16),
}

/// Which define-function action a function is written as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FunctionStyle {
    /// `DefineFunction2` (SWF 7+): own registers, preloaded `this`/`super`/`arguments`.
    Registers,
    /// `DefineFunction` (SWF 5/6): parameters by name only, everything in variables.
    Named,
}

/// A nested function, its body already assembled.
#[derive(Clone, Debug)]
pub struct FunctionCode {
    pub style: FunctionStyle,
    pub params: Vec<(String, Option<NonZeroU8>)>,
    pub register_count: u8,
    pub flags: FunctionFlags,
    pub body: Vec<u8>,
}

#[derive(Clone, Debug)]
enum Item {
    /// An action without label operands (and owning no data).
    Plain(Action<'static>),
    Push(Vec<PushValue>),
    Jump(Label),
    If(Label),
    Place(Label),
    Function(FunctionCode),
    /// An empty `DefineFunction` (what MTASC passes to `addProperty` for a missing accessor).
    EmptyFunction,
    /// `With`: the body runs from after this action to `end`.
    With { end: Label },
    /// `Try`: try body up to `catch_start`, catch body up to `finally_start`, finally up to `end`.
    Try { catch_start: Label, finally_start: Label, end: Label, has_catch: bool, has_finally: bool, catch_register: u8 },
    /// An action the `swf` crate has no constructor for (`GetUrl2` with both flags, `FSCommand2`).
    Raw { opcode: u8, data: Vec<u8> },
}

/// Why a block of actions could not be laid out.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AsmError {
    /// A jump or block length beyond what AVM1's 16-bit fields can hold.
    TooLarge,
}

#[derive(Default)]
pub struct Assembler {
    items: Vec<Item>,
    labels: u32,
}

impl Assembler {
    pub fn new() -> Assembler {
        Assembler::default()
    }

    pub fn new_label(&mut self) -> Label {
        self.labels += 1;
        Label(self.labels - 1)
    }

    /// Puts `label` here. A label also ends push merging, since code may jump between pushes.
    pub fn place(&mut self, label: Label) {
        self.items.push(Item::Place(label));
    }

    pub fn action(&mut self, action: Action<'static>) {
        self.items.push(Item::Plain(action));
    }

    /// Pushes values, merged into the previous `Push` when nothing lies between (as MTASC does).
    pub fn push(&mut self, values: Vec<PushValue>) {
        if let Some(Item::Push(previous)) = self.items.last_mut() {
            previous.extend(values);
        } else {
            self.items.push(Item::Push(values));
        }
    }

    pub fn push_one(&mut self, value: PushValue) {
        self.push(vec![value]);
    }

    pub fn jump(&mut self, target: Label) {
        self.items.push(Item::Jump(target));
    }

    pub fn jump_if(&mut self, target: Label) {
        self.items.push(Item::If(target));
    }

    pub fn store_register(&mut self, register: u8) {
        self.action(Action::StoreRegister(StoreRegister { register }));
    }

    pub fn function(&mut self, code: FunctionCode) {
        self.items.push(Item::Function(code));
    }

    pub fn empty_function(&mut self) {
        self.items.push(Item::EmptyFunction);
    }

    pub fn with_block(&mut self, end: Label) {
        self.items.push(Item::With { end });
    }

    pub fn try_block(&mut self, catch_start: Label, finally_start: Label, end: Label, has_catch: bool, has_finally: bool, catch_register: u8) {
        self.items.push(Item::Try { catch_start, finally_start, end, has_catch, has_finally, catch_register });
    }

    pub fn raw(&mut self, opcode: u8, data: Vec<u8>) {
        self.items.push(Item::Raw { opcode, data });
    }

    /// Lays the code out; `end_action` appends the `End` action a tag's action list needs.
    pub fn finish(&self, end_action: bool) -> Result<Vec<u8>, AsmError> {
        // Items without label operands are written once, into `written`; their sizes and the
        // fixed sizes of the others place every label.
        let mut written = Vec::new();
        let sizes: Vec<usize> = self.items.iter().map(|item| write_unlabelled(&mut written, item)).collect::<Result<_, _>>()?;
        let label_offsets = self.label_offsets(&sizes);
        let mut out = Vec::with_capacity(sizes.iter().sum::<usize>() + 1);
        let mut offset = 0usize;
        let mut from_written = 0usize;
        for (item, size) in self.items.iter().zip(&sizes) {
            let end_of_item = offset + size;
            let resolve = |label: &Label| label_offsets[label.0 as usize];
            match item {
                Item::Place(_) => {}
                Item::Jump(target) => {
                    let delta = jump_delta(end_of_item, resolve(target))?;
                    write_action(&mut out, &Action::Jump(Jump { offset: delta }));
                }
                Item::If(target) => {
                    let delta = jump_delta(end_of_item, resolve(target))?;
                    write_action(&mut out, &Action::If(swf::avm1::types::If { offset: delta }));
                }
                Item::With { end } => {
                    let length = block_length(end_of_item, resolve(end))?;
                    write_action(&mut out, &raw_action(opcode_of(&Action::With(With { actions: &[] })), &length.to_le_bytes()));
                }
                Item::Try { catch_start, finally_start, end, has_catch, has_finally, catch_register } => {
                    let try_len = block_length(end_of_item, resolve(catch_start))?;
                    let catch_len = block_length(resolve(catch_start), resolve(finally_start))?;
                    let finally_len = block_length(resolve(finally_start), resolve(end))?;
                    let data = try_header(try_len, catch_len, finally_len, *has_catch, *has_finally, *catch_register);
                    let opcode = opcode_of(&Action::Try(Try { try_body: &[], catch_body: None, finally_body: None }));
                    write_action(&mut out, &raw_action(opcode, &data));
                }
                _ => {
                    out.extend_from_slice(&written[from_written..from_written + size]);
                    from_written += size;
                }
            }
            offset = end_of_item;
        }
        if end_action {
            out.push(0);
        }
        Ok(out)
    }

    /// Byte offset of every label, from the item sizes.
    fn label_offsets(&self, sizes: &[usize]) -> Vec<usize> {
        let mut offsets = vec![0usize; self.labels as usize];
        let mut offset = 0usize;
        for (item, size) in self.items.iter().zip(sizes) {
            if let Item::Place(label) = item {
                offsets[label.0 as usize] = offset;
            }
            offset += size;
        }
        offsets
    }

    /// Where the code ends now, to measure what is added after it with [`Assembler::byte_len_since`].
    pub fn mark(&self) -> usize {
        self.items.len()
    }

    /// Size in bytes of the code added since `mark` (without a final `End`).
    pub fn byte_len_since(&self, mark: usize) -> Result<usize, AsmError> {
        self.items[mark..].iter().map(item_size).sum()
    }
}

fn jump_delta(from: usize, to: usize) -> Result<i16, AsmError> {
    i16::try_from(to as i64 - from as i64).map_err(|_| AsmError::TooLarge)
}

fn block_length(from: usize, to: usize) -> Result<u16, AsmError> {
    u16::try_from(to.checked_sub(from).ok_or(AsmError::TooLarge)?).map_err(|_| AsmError::TooLarge)
}

fn try_header(try_len: u16, catch_len: u16, finally_len: u16, has_catch: bool, has_finally: bool, register: u8) -> Vec<u8> {
    let mut flags = TryFlags::CATCH_IN_REGISTER;
    flags.set(TryFlags::CATCH_BLOCK, has_catch);
    flags.set(TryFlags::FINALLY_BLOCK, has_finally);
    let mut data = vec![flags.bits()];
    data.extend_from_slice(&try_len.to_le_bytes());
    data.extend_from_slice(&catch_len.to_le_bytes());
    data.extend_from_slice(&finally_len.to_le_bytes());
    data.push(register);
    data
}

/// A With or Try header is written alone (its body is the code laid out after it), so
/// it goes out as raw bytes under the opcode the `swf` crate writes for the action.
fn raw_action<'a>(opcode: u8, data: &'a [u8]) -> Action<'a> {
    Action::Unknown(Unknown { opcode, data })
}

fn opcode_of(action: &Action) -> u8 {
    let mut bytes = Vec::new();
    write_action(&mut bytes, action);
    bytes[0]
}

/// The size of a label or of an item with label operands, fixed whatever the labels' offsets.
fn labelled_size(item: &Item) -> Option<usize> {
    match item {
        Item::Place(_) => Some(0),
        Item::Jump(_) | Item::If(_) | Item::With { .. } => Some(5),
        Item::Try { .. } => Some(11),
        _ => None,
    }
}

fn item_size(item: &Item) -> Result<usize, AsmError> {
    write_unlabelled(&mut Vec::new(), item)
}

/// Appends an item without label operands to `out`; either way, the item's size.
fn write_unlabelled(out: &mut Vec<u8>, item: &Item) -> Result<usize, AsmError> {
    match labelled_size(item) {
        Some(size) => Ok(size),
        None => {
            let start = out.len();
            write_item(out, item)?;
            Ok(out.len() - start)
        }
    }
}

/// Writes an item that needs no label resolution.
fn write_item(out: &mut Vec<u8>, item: &Item) -> Result<(), AsmError> {
    match item {
        Item::Plain(action) => write_checked(out, action),
        Item::Push(values) => {
            let values: Vec<Value> = values.iter().map(swf_value).collect();
            write_checked(out, &Action::Push(Push { values }))
        }
        Item::Function(code) if code.style == FunctionStyle::Named => {
            let params = code.params.iter().map(|(name, _)| SwfStr::from_utf8_str(name)).collect();
            write_checked(out, &Action::DefineFunction(DefineFunction { name: SwfStr::from_utf8_str(""), params, actions: &code.body }))
        }
        Item::Function(code) => {
            let params = code
                .params
                .iter()
                .map(|(name, register)| FunctionParam { name: SwfStr::from_utf8_str(name), register_index: *register })
                .collect();
            let function = DefineFunction2 {
                name: SwfStr::from_utf8_str(""),
                register_count: code.register_count,
                params,
                flags: code.flags,
                actions: &code.body,
            };
            write_checked(out, &Action::DefineFunction2(function))
        }
        Item::EmptyFunction => write_checked(
            out,
            &Action::DefineFunction(DefineFunction { name: SwfStr::from_utf8_str(""), params: Vec::new(), actions: &[] }),
        ),
        Item::Raw { opcode, data } => write_checked(out, &raw_action(*opcode, data)),
        Item::Place(_) | Item::Jump(_) | Item::If(_) | Item::With { .. } | Item::Try { .. } => Ok(()),
    }
}

fn swf_value(value: &PushValue) -> Value<'_> {
    match value {
        PushValue::Undefined => Value::Undefined,
        PushValue::Null => Value::Null,
        PushValue::Bool(b) => Value::Bool(*b),
        PushValue::Int(i) => Value::Int(*i),
        PushValue::Double(d) => Value::Double(*d),
        PushValue::Str(s) => Value::Str(SwfStr::from_utf8_str(s)),
        PushValue::Register(r) => Value::Register(*r),
        PushValue::Pool(i) => Value::ConstantPool(*i),
    }
}

/// Writes one action; a field overflowing 16 bits (a huge function body) is `TooLarge`.
fn write_checked(out: &mut Vec<u8>, action: &Action) -> Result<(), AsmError> {
    Writer::new(&mut *out, 8).write_action(action).map_err(|_| AsmError::TooLarge)
}

/// Writes an action whose fields are known to fit.
fn write_action(out: &mut Vec<u8>, action: &Action) {
    // Jump, If, With and Try headers have fixed small fields checked above; writing to a
    // Vec cannot fail otherwise.
    let _ = Writer::new(&mut *out, 8).write_action(action);
}

#[cfg(test)]
mod tests {
    use super::*;
    use swf::avm1::read::Reader;

    fn decode(bytes: &[u8]) -> Vec<Action<'_>> {
        let mut reader = Reader::new(bytes, 8);
        let mut actions = Vec::new();
        while !reader.get_ref().is_empty() {
            actions.push(reader.read_action().expect("valid action"));
        }
        actions
    }

    #[test]
    fn forward_jump_skips_the_code_between() {
        let mut asm = Assembler::new();
        let end = asm.new_label();
        asm.jump(end);
        asm.action(Action::Add2); // 1 byte
        asm.push_one(PushValue::Int(7)); // 1 + 2 + 5 = 8 bytes
        asm.place(end);
        asm.action(Action::Pop);
        let bytes = asm.finish(false).unwrap();
        let actions = decode(&bytes);
        assert_eq!(actions[0], Action::Jump(Jump { offset: 9 }));
        assert_eq!(actions[3], Action::Pop);
    }

    #[test]
    fn backward_jump_counts_itself() {
        let mut asm = Assembler::new();
        let start = asm.new_label();
        asm.place(start);
        asm.action(Action::Pop); // 1 byte
        asm.jump_if(start); // 5 bytes: offset back over itself and the Pop
        let bytes = asm.finish(false).unwrap();
        let actions = decode(&bytes);
        assert_eq!(actions[1], Action::If(swf::avm1::types::If { offset: -6 }));
    }

    #[test]
    fn consecutive_pushes_merge_but_not_across_labels() {
        let mut asm = Assembler::new();
        asm.push_one(PushValue::Int(1));
        asm.push_one(PushValue::Pool(0));
        let here = asm.new_label();
        asm.place(here);
        asm.push_one(PushValue::Null);
        let bytes = asm.finish(false).unwrap();
        let actions = decode(&bytes);
        assert_eq!(actions.len(), 2);
        assert_eq!(actions[0], Action::Push(Push { values: vec![Value::Int(1), Value::ConstantPool(0)] }));
        assert_eq!(actions[1], Action::Push(Push { values: vec![Value::Null] }));
    }

    #[test]
    fn with_block_length_covers_its_body() {
        let mut asm = Assembler::new();
        let end = asm.new_label();
        asm.with_block(end);
        asm.action(Action::Pop);
        asm.action(Action::Pop);
        asm.place(end);
        let bytes = asm.finish(true).unwrap();
        let actions = decode(&bytes);
        match &actions[0] {
            Action::With(with) => assert_eq!(with.actions.len(), 2),
            other => panic!("expected With, got {other:?}"),
        }
        assert_eq!(*bytes.last().unwrap(), 0, "End action");
    }

    #[test]
    fn try_block_lengths_are_decoded_back() {
        let mut asm = Assembler::new();
        let (catch, finally, end) = (asm.new_label(), asm.new_label(), asm.new_label());
        asm.try_block(catch, finally, end, true, true, 3);
        asm.action(Action::Pop);
        asm.place(catch);
        asm.action(Action::Pop);
        asm.action(Action::Pop);
        asm.place(finally);
        asm.action(Action::Trace);
        asm.place(end);
        let bytes = asm.finish(false).unwrap();
        match &decode(&bytes)[0] {
            Action::Try(t) => {
                assert_eq!(t.try_body.len(), 1);
                let (var, catch_body) = t.catch_body.as_ref().unwrap();
                assert_eq!(*var, swf::avm1::types::CatchVar::Register(3));
                assert_eq!(catch_body.len(), 2);
                assert_eq!(t.finally_body.unwrap(), &[0x26u8][..]);
            }
            other => panic!("expected Try, got {other:?}"),
        }
    }

    #[test]
    fn function_body_is_embedded() {
        let mut inner = Assembler::new();
        inner.push_one(PushValue::Register(1));
        inner.action(Action::Return);
        let body = inner.finish(false).unwrap();
        let mut asm = Assembler::new();
        asm.function(FunctionCode {
            style: FunctionStyle::Registers,
            params: vec![("a".into(), NonZeroU8::new(2))],
            register_count: 3,
            flags: FunctionFlags::PRELOAD_THIS | FunctionFlags::SUPPRESS_ARGUMENTS | FunctionFlags::SUPPRESS_SUPER,
            body: body.clone(),
        });
        let bytes = asm.finish(false).unwrap();
        match &decode(&bytes)[0] {
            Action::DefineFunction2(f) => {
                assert_eq!(f.actions, &body[..]);
                assert_eq!(f.register_count, 3);
                assert_eq!(f.params[0].register_index, NonZeroU8::new(2));
            }
            other => panic!("expected DefineFunction2, got {other:?}"),
        }
    }

    #[test]
    fn jump_beyond_16_bits_is_an_error() {
        let mut asm = Assembler::new();
        let end = asm.new_label();
        asm.jump(end);
        for _ in 0..40_000 {
            asm.action(Action::Pop);
        }
        asm.place(end);
        assert_eq!(asm.finish(false), Err(AsmError::TooLarge));
    }
}
