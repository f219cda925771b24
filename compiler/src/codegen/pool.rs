//! The constant pool of one action block: strings numbered in order of first use.

use rustc_hash::FxHashMap;

use swf::avm1::types::{Action, ConstantPool as SwfConstantPool};
use swf::SwfStr;

use super::asm::PushValue;

/// The `ConstantPool` action's length field is 16 bits: 2 bytes of count, then each
/// string with its terminating zero.
const MAX_POOL_BYTES: usize = 0xFFFF;

#[derive(Default)]
pub struct ConstantPool {
    strings: Vec<String>,
    /// Lookup only; the output order comes from `strings`.
    index: FxHashMap<String, u16>,
    bytes: usize,
}

impl ConstantPool {
    pub fn new() -> ConstantPool {
        ConstantPool { bytes: 2, ..ConstantPool::default() }
    }

    /// The push value for `text`: its pool index, or the string itself once the pool is full.
    pub fn value(&mut self, text: &str) -> PushValue {
        if let Some(&i) = self.index.get(text) {
            return PushValue::Pool(i);
        }
        let cost = text.len() + 1;
        if self.strings.len() >= u16::MAX as usize || self.bytes + cost > MAX_POOL_BYTES || text.contains('\0') {
            return PushValue::Str(text.to_string());
        }
        let i = self.strings.len() as u16;
        self.strings.push(text.to_string());
        self.index.insert(text.to_string(), i);
        self.bytes += cost;
        PushValue::Pool(i)
    }

    pub fn strings(&self) -> &[String] {
        &self.strings
    }

    /// The `ConstantPool` action's bytes.
    pub fn action_bytes(&self) -> Vec<u8> {
        let strings = self.strings.iter().map(|s| SwfStr::from_utf8_str(s)).collect();
        let mut out = Vec::new();
        // The pool's size is capped above, so writing it cannot fail.
        let _ = swf::avm1::write::Writer::new(&mut out, 8).write_action(&Action::ConstantPool(SwfConstantPool { strings }));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_are_numbered_in_first_use_order() {
        let mut pool = ConstantPool::new();
        assert_eq!(pool.value("b"), PushValue::Pool(0));
        assert_eq!(pool.value("a"), PushValue::Pool(1));
        assert_eq!(pool.value("b"), PushValue::Pool(0));
        assert_eq!(pool.strings(), ["b", "a"]);
    }

    #[test]
    fn pool_action_decodes_back() {
        let mut pool = ConstantPool::new();
        pool.value("_global");
        pool.value("prototype");
        let bytes = pool.action_bytes();
        let mut reader = swf::avm1::read::Reader::new(&bytes, 8);
        match reader.read_action().unwrap() {
            Action::ConstantPool(p) => {
                let names: Vec<&[u8]> = p.strings.iter().map(|s| s.as_bytes()).collect();
                assert_eq!(names, [&b"_global"[..], &b"prototype"[..]]);
            }
            other => panic!("expected ConstantPool, got {other:?}"),
        }
    }

    #[test]
    fn a_full_pool_falls_back_to_inline_strings() {
        let mut pool = ConstantPool::new();
        let long = "x".repeat(40_000);
        assert_eq!(pool.value(&long), PushValue::Pool(0));
        let other = "y".repeat(40_000);
        assert_eq!(pool.value(&other), PushValue::Str(other.clone()));
        assert!(pool.action_bytes().len() < 0x10000 + 3);
    }
}
