//! A tiny interpreter for the AVM1 subset the code generator emits, enough to run test
//! programs: values, objects, registers, scopes with closures, calls, jumps, for-in.
//! It checks control flow and stack discipline, not Flash's every coercion rule.
//! Properties made with `addProperty` and the `super` object are modelled too.

use std::collections::HashMap;

use swf::avm1::read::Reader;
use swf::avm1::types::{Action, FunctionFlags, Value};

#[derive(Clone, Debug, PartialEq)]
pub enum V {
    Undefined,
    Null,
    Bool(bool),
    Num(f64),
    Str(String),
    Obj(usize),
}

type Native = fn(&mut Vm, &V, &[V]) -> V;

#[derive(Clone)]
enum Func {
    Code { body: Vec<u8>, params: Vec<(String, u8)>, registers: u8, flags: FunctionFlags, pool: Vec<String>, scope: Vec<usize> },
    Native(Native),
}

#[derive(Clone, Default)]
struct Object {
    props: Vec<(String, V)>,
    func: Option<Func>,
    /// `addProperty(name, getter, setter)` entries.
    accessors: Vec<(String, V, V)>,
    /// Set on a `super` object: what it stands for.
    super_of: Option<SuperOf>,
}

/// A `super` object looks members up from the superclass prototype (its `__proto__`),
/// calls them on `this`, and as a function calls the superclass constructor.
#[derive(Clone)]
struct SuperOf {
    this: V,
    constructor: V,
}

pub struct Vm {
    heap: Vec<Object>,
    pub stack: Vec<V>,
    pub traces: Vec<String>,
    pub globals: HashMap<String, V>,
    array_prototype: usize,
}

impl Default for Vm {
    fn default() -> Vm {
        let mut vm = Vm { heap: vec![Object::default()], stack: Vec::new(), traces: Vec::new(), globals: HashMap::new(), array_prototype: 0 };
        vm.native("ASSetPropFlags", |_, _, _| V::Undefined);
        let push = vm.alloc(Object { func: Some(Func::Native(array_push)), ..Object::default() });
        vm.array_prototype = vm.alloc(Object { props: vec![("push".into(), V::Obj(push))], ..Object::default() });
        vm
    }
}

struct Frame {
    registers: Vec<V>,
    /// Activation objects, innermost last; the global object is searched after them.
    scope: Vec<usize>,
    this: V,
}

const GLOBAL: usize = 0;

impl Vm {
    pub fn native(&mut self, name: &str, f: Native) {
        let id = self.alloc(Object { func: Some(Func::Native(f)), ..Object::default() });
        self.set_prop(GLOBAL, name, V::Obj(id));
    }

    fn alloc(&mut self, object: Object) -> usize {
        self.heap.push(object);
        self.heap.len() - 1
    }

    fn get_prop(&self, id: usize, name: &str) -> V {
        if id == GLOBAL {
            if let Some(v) = self.globals.get(name) {
                return v.clone();
            }
        }
        let mut object = id;
        for _ in 0..64 {
            let props = &self.heap[object].props;
            if let Some((_, v)) = props.iter().find(|(k, _)| k == name) {
                return v.clone();
            }
            match props.iter().find(|(k, _)| k == "__proto__") {
                Some((_, V::Obj(next))) => object = *next,
                _ => break,
            }
        }
        V::Undefined
    }

    fn has_prop(&self, id: usize, name: &str) -> bool {
        (id == GLOBAL && self.globals.contains_key(name)) || self.heap[id].props.iter().any(|(k, _)| k == name)
    }

    fn set_prop(&mut self, id: usize, name: &str, value: V) {
        if id == GLOBAL {
            self.globals.insert(name.to_string(), value);
            return;
        }
        let props = &mut self.heap[id].props;
        match props.iter_mut().find(|(k, _)| k == name) {
            Some(slot) => slot.1 = value,
            None => props.push((name.to_string(), value)),
        }
    }

    /// Runs a top-level action block (a DoInitAction body).
    pub fn run_block(&mut self, code: &[u8]) -> Result<(), String> {
        let timeline = V::Obj(self.alloc(Object::default()));
        let mut frame = Frame { registers: vec![V::Undefined; 4], scope: Vec::new(), this: timeline };
        self.exec(code, &mut Vec::new(), &mut frame).map(|_| ())
    }

    /// Runs a frame's actions as the player runs them, the timeline (returned) on the
    /// scope chain: a `var` there, and a function statement, are its properties.
    pub fn run_frame(&mut self, code: &[u8]) -> Result<usize, String> {
        let timeline = self.alloc(Object::default());
        let mut frame = Frame { registers: vec![V::Undefined; 4], scope: vec![timeline], this: V::Obj(timeline) };
        self.exec(code, &mut Vec::new(), &mut frame).map(|_| timeline)
    }

    /// A property of an object, its own (not its prototypes').
    pub fn own_property(&self, object: usize, name: &str) -> Option<V> {
        self.heap[object].props.iter().find(|(k, _)| k == name).map(|(_, v)| v.clone())
    }

    /// Calls `_global.<class>.<method>(args)`, leaving its result on the stack.
    pub fn call_static(&mut self, class: &str, method: &str, args: Vec<V>) -> Result<(), String> {
        let V::Obj(c) = self.get_prop(GLOBAL, class) else { return Err(format!("no class {class}")) };
        let f = self.get_prop(c, method);
        let result = self.call(&f, V::Obj(c), args)?;
        self.stack.push(result);
        Ok(())
    }

    fn call(&mut self, f: &V, this: V, args: Vec<V>) -> Result<V, String> {
        let V::Obj(id) = f else {
            // `super()` of a class whose superclass the VM lacks (Object) reaches here.
            return if *f == V::Undefined { Ok(V::Undefined) } else { Err(format!("not a function: {f:?}")) };
        };
        match self.heap[*id].func.clone() {
            Some(Func::Native(native)) => Ok(native(self, &this, &args)),
            Some(Func::Code { body, params, registers, flags, mut pool, scope }) => {
                let activation = self.alloc(Object::default());
                let mut scope = scope;
                scope.push(activation);
                let mut frame = Frame { registers: vec![V::Undefined; registers.max(1) as usize], scope, this: this.clone() };
                let mut next = 1;
                if flags.contains(FunctionFlags::PRELOAD_THIS) {
                    frame.registers[next] = this;
                    next += 1;
                }
                if flags.contains(FunctionFlags::PRELOAD_ARGUMENTS) {
                    let array = self.array(args.clone());
                    frame.registers[next] = array;
                    next += 1;
                }
                if flags.contains(FunctionFlags::PRELOAD_SUPER) {
                    frame.registers[next] = self.super_object(*id, &frame.this);
                }
                for (i, (name, register)) in params.iter().enumerate() {
                    let value = args.get(i).cloned().unwrap_or(V::Undefined);
                    if *register == 0 {
                        self.set_prop(activation, name, value);
                    } else {
                        frame.registers[*register as usize] = value;
                    }
                }
                Ok(self.exec(&body, &mut pool, &mut frame)?.unwrap_or(V::Undefined))
            }
            None => Err("object is not callable".into()),
        }
    }

    fn construct(&mut self, constructor: &V, args: Vec<V>) -> Result<V, String> {
        let prototype = self.member_of(constructor, "prototype");
        let object = V::Obj(self.alloc(Object { props: vec![("__proto__".into(), prototype)], ..Object::default() }));
        self.call(constructor, object.clone(), args)?;
        Ok(object)
    }

    fn array(&mut self, items: Vec<V>) -> V {
        let mut props: Vec<(String, V)> = items.iter().enumerate().map(|(i, v)| (i.to_string(), v.clone())).collect();
        props.push(("length".into(), V::Num(items.len() as f64)));
        props.push(("__proto__".into(), V::Obj(self.array_prototype)));
        V::Obj(self.alloc(Object { props, ..Object::default() }))
    }

    /// The `super` of function `f` called on `this`: from the prototype holding `f` (found
    /// up `this`'s chain), or for a constructor from its own prototype.
    fn super_object(&mut self, f: usize, this: &V) -> V {
        let mut holder = None;
        let mut object = self.member_of(this, "__proto__");
        for _ in 0..64 {
            let V::Obj(id) = object else { break };
            // A prototype's `__constructor__` is the superclass, not a method it holds.
            if self.heap[id].props.iter().any(|(k, v)| *v == V::Obj(f) && k != "__constructor__" && k != "__proto__") {
                holder = Some(id);
                break;
            }
            object = self.own_prop(id, "__proto__");
        }
        let holder = match holder {
            Some(id) => V::Obj(id),
            None => self.get_prop(f, "prototype"),
        };
        let proto = self.member_of(&holder, "__proto__");
        let constructor = self.member_of(&holder, "__constructor__");
        let super_of = SuperOf { this: this.clone(), constructor };
        V::Obj(self.alloc(Object { props: vec![("__proto__".into(), proto)], super_of: Some(super_of), ..Object::default() }))
    }

    fn own_prop(&self, id: usize, name: &str) -> V {
        self.heap[id].props.iter().find(|(k, _)| k == name).map_or(V::Undefined, |(_, v)| v.clone())
    }

    /// The getter and setter `name` has on the object or up its chain, met before any
    /// plain property of that name.
    fn accessor(&self, object: &V, name: &str) -> Option<(V, V)> {
        let V::Obj(mut id) = object else { return None };
        for _ in 0..64 {
            let o = &self.heap[id];
            if let Some((_, get, set)) = o.accessors.iter().find(|(k, _, _)| k == name) {
                return Some((get.clone(), set.clone()));
            }
            if o.props.iter().any(|(k, _)| k == name) {
                return None;
            }
            match o.props.iter().find(|(k, _)| k == "__proto__") {
                Some((_, V::Obj(next))) => id = *next,
                _ => return None,
            }
        }
        None
    }

    /// The `this` an accessor or method reached through `object` runs on.
    fn receiver(&self, object: &V) -> V {
        match object {
            V::Obj(id) => self.heap[*id].super_of.as_ref().map_or_else(|| object.clone(), |s| s.this.clone()),
            _ => object.clone(),
        }
    }

    /// GetMember: a getter is called on the receiver.
    fn get_member(&mut self, object: &V, name: &str) -> Result<V, String> {
        match self.accessor(object, name) {
            Some((getter, _)) if getter != V::Null && getter != V::Undefined => {
                let this = self.receiver(object);
                self.call(&getter, this, Vec::new())
            }
            Some(_) => Ok(V::Undefined),
            None => Ok(self.member_of(object, name)),
        }
    }

    /// SetMember: a setter is called on the receiver; a property without one stays unchanged.
    fn set_member(&mut self, object: &V, name: &str, value: V) -> Result<(), String> {
        match self.accessor(object, name) {
            Some((_, setter)) if setter != V::Null && setter != V::Undefined => {
                let this = self.receiver(object);
                self.call(&setter, this, vec![value]).map(|_| ())
            }
            Some(_) => Ok(()),
            None => {
                if let V::Obj(id) = object {
                    self.set_prop(*id, name, value);
                }
                Ok(())
            }
        }
    }

    fn pop(&mut self) -> V {
        self.stack.pop().unwrap_or(V::Undefined)
    }

    fn pop_args(&mut self) -> Vec<V> {
        let n = to_num(&self.pop()) as usize;
        (0..n).map(|_| self.pop()).collect()
    }

    fn lookup(&self, frame: &Frame, name: &str) -> V {
        match name {
            "this" => return frame.this.clone(),
            "_global" => return V::Obj(GLOBAL),
            _ => {}
        }
        for &scope in frame.scope.iter().rev() {
            if self.has_prop(scope, name) {
                return self.get_prop(scope, name);
            }
        }
        self.get_prop(GLOBAL, name)
    }

    fn assign_variable(&mut self, frame: &Frame, name: &str, value: V) {
        let holder = frame.scope.iter().rev().copied().find(|&s| self.has_prop(s, name));
        // A name declared nowhere is set where the code runs from (here: the globals).
        let holder = holder.unwrap_or(GLOBAL);
        self.set_prop(holder, name, value);
    }

    fn member_of(&self, object: &V, name: &str) -> V {
        match object {
            V::Obj(id) => self.get_prop(*id, name),
            V::Str(s) if name == "length" => V::Num(s.chars().count() as f64),
            _ => V::Undefined,
        }
    }

    fn exec(&mut self, code: &[u8], pool: &mut Vec<String>, frame: &mut Frame) -> Result<Option<V>, String> {
        let mut reader = Reader::new(code, 8);
        let mut steps = 0;
        while !reader.get_ref().is_empty() {
            steps += 1;
            if steps > 100_000 {
                return Err("too many steps".into());
            }
            let action = reader.read_action().map_err(|e| e.to_string())?;
            let mut jump = None;
            match action {
                Action::End => break,
                Action::ConstantPool(p) => *pool = p.strings.iter().map(|s| s.to_string_lossy(swf::UTF_8)).collect(),
                Action::Push(push) => {
                    for value in push.values {
                        let v = match value {
                            Value::Undefined => V::Undefined,
                            Value::Null => V::Null,
                            Value::Bool(b) => V::Bool(b),
                            Value::Int(i) => V::Num(i as f64),
                            Value::Float(f) => V::Num(f as f64),
                            Value::Double(d) => V::Num(d),
                            Value::Str(s) => V::Str(s.to_string_lossy(swf::UTF_8)),
                            Value::Register(r) => frame.registers.get(r as usize).cloned().unwrap_or(V::Undefined),
                            Value::ConstantPool(i) => V::Str(pool[i as usize].clone()),
                        };
                        self.stack.push(v);
                    }
                }
                Action::Pop => {
                    self.pop();
                }
                Action::PushDuplicate => {
                    let v = self.stack.last().cloned().unwrap_or(V::Undefined);
                    self.stack.push(v);
                }
                Action::StackSwap => {
                    let (a, b) = (self.pop(), self.pop());
                    self.stack.push(a);
                    self.stack.push(b);
                }
                Action::StoreRegister(s) => {
                    let v = self.stack.last().cloned().unwrap_or(V::Undefined);
                    frame.registers[s.register as usize] = v;
                }
                Action::GetVariable => {
                    let name = to_str(&self.pop());
                    let v = self.lookup(frame, &name);
                    self.stack.push(v);
                }
                Action::SetVariable => {
                    let value = self.pop();
                    let name = to_str(&self.pop());
                    self.assign_variable(frame, &name, value);
                }
                Action::DefineLocal => {
                    let value = self.pop();
                    let name = to_str(&self.pop());
                    let holder = frame.scope.last().copied().unwrap_or(GLOBAL);
                    self.set_prop(holder, &name, value);
                }
                Action::DefineLocal2 => {
                    let name = to_str(&self.pop());
                    let holder = frame.scope.last().copied().unwrap_or(GLOBAL);
                    if !self.has_prop(holder, &name) {
                        self.set_prop(holder, &name, V::Undefined);
                    }
                }
                Action::GetMember => {
                    let name = to_str(&self.pop());
                    let object = self.pop();
                    let v = self.get_member(&object, &name)?;
                    self.stack.push(v);
                }
                Action::SetMember => {
                    let value = self.pop();
                    let name = to_str(&self.pop());
                    let object = self.pop();
                    self.set_member(&object, &name, value)?;
                }
                Action::Add2 => {
                    let (b, a) = (self.pop(), self.pop());
                    let v = if matches!(a, V::Str(_)) || matches!(b, V::Str(_)) { V::Str(to_str(&a) + &to_str(&b)) } else { V::Num(to_num(&a) + to_num(&b)) };
                    self.stack.push(v);
                }
                Action::Subtract => self.arith(|a, b| a - b),
                Action::Multiply => self.arith(|a, b| a * b),
                Action::Divide => self.arith(|a, b| a / b),
                Action::Modulo => self.arith(|a, b| a % b),
                Action::Less2 => self.compare(|a, b| a < b),
                Action::Greater => self.compare(|a, b| a > b),
                Action::Equals2 => {
                    let (b, a) = (self.pop(), self.pop());
                    self.stack.push(V::Bool(loose_equals(&a, &b)));
                }
                Action::StrictEquals => {
                    let (b, a) = (self.pop(), self.pop());
                    self.stack.push(V::Bool(a == b));
                }
                Action::Not => {
                    let v = self.pop();
                    self.stack.push(V::Bool(!truthy(&v)));
                }
                Action::Increment => {
                    let v = to_num(&self.pop());
                    self.stack.push(V::Num(v + 1.0));
                }
                Action::Decrement => {
                    let v = to_num(&self.pop());
                    self.stack.push(V::Num(v - 1.0));
                }
                Action::ToNumber => {
                    let v = to_num(&self.pop());
                    self.stack.push(V::Num(v));
                }
                Action::ToInteger => {
                    let v = to_num(&self.pop());
                    self.stack.push(V::Num(v.trunc()));
                }
                Action::ToString => {
                    let v = to_str(&self.pop());
                    self.stack.push(V::Str(v));
                }
                Action::Trace => {
                    let v = self.pop();
                    self.traces.push(to_str(&v));
                }
                Action::Jump(j) => jump = Some(j.offset),
                Action::If(i) => {
                    if truthy(&self.pop()) {
                        jump = Some(i.offset);
                    }
                }
                Action::InitObject => {
                    let n = to_num(&self.pop()) as usize;
                    let mut props = Vec::new();
                    for _ in 0..n {
                        let value = self.pop();
                        let name = to_str(&self.pop());
                        props.push((name, value));
                    }
                    props.reverse();
                    let id = self.alloc(Object { props, ..Object::default() });
                    self.stack.push(V::Obj(id));
                }
                Action::InitArray => {
                    let items = self.pop_args();
                    let array = self.array(items);
                    self.stack.push(array);
                }
                Action::NewObject => {
                    let name = to_str(&self.pop());
                    let args = self.pop_args();
                    let object = if name == "Object" {
                        V::Obj(self.alloc(Object::default()))
                    } else {
                        let constructor = self.lookup(frame, &name);
                        self.construct(&constructor, args)?
                    };
                    self.stack.push(object);
                }
                Action::NewMethod => {
                    let name = self.pop();
                    let object = self.pop();
                    let args = self.pop_args();
                    let constructor = match &name {
                        V::Undefined => object,
                        other => self.member_of(&object, &to_str(other)),
                    };
                    let made = self.construct(&constructor, args)?;
                    self.stack.push(made);
                }
                Action::DefineFunction2(f) => {
                    let params = f.params.iter().map(|p| (p.name.to_string_lossy(swf::UTF_8), p.register_index.map_or(0, |r| r.get()))).collect();
                    let func = Func::Code { body: f.actions.to_vec(), params, registers: f.register_count, flags: f.flags, pool: pool.clone(), scope: frame.scope.clone() };
                    let id = self.alloc(Object { props: vec![("prototype".into(), V::Undefined)], func: Some(func), ..Object::default() });
                    let prototype = self.alloc(Object::default());
                    self.heap[id].props[0].1 = V::Obj(prototype);
                    self.stack.push(V::Obj(id));
                }
                Action::DefineFunction(f) => {
                    // SWF 5/6 functions: parameters by name, no preloads, the four registers.
                    let params = f.params.iter().map(|p| (p.to_string_lossy(swf::UTF_8), 0)).collect();
                    let func = Func::Code { body: f.actions.to_vec(), params, registers: 4, flags: FunctionFlags::empty(), pool: pool.clone(), scope: frame.scope.clone() };
                    let prototype = self.alloc(Object::default());
                    let id = self.alloc(Object { props: vec![("prototype".into(), V::Obj(prototype))], func: Some(func), ..Object::default() });
                    self.stack.push(V::Obj(id));
                }
                Action::CallFunction => {
                    let name = to_str(&self.pop());
                    let args = self.pop_args();
                    let f = self.lookup(frame, &name);
                    let result = self.call(&f, V::Undefined, args)?;
                    self.stack.push(result);
                }
                Action::CallMethod => {
                    let name = self.pop();
                    let object = self.pop();
                    let args = self.pop_args();
                    let is_function_call = name == V::Str("call".into()) && self.is_code_function(&object);
                    if name == V::Str("addProperty".into()) && self.member_of(&object, "addProperty") == V::Undefined {
                        // Object.prototype.addProperty(name, getter, setter)
                        if let (V::Obj(id), [property, getter, setter]) = (&object, args.as_slice()) {
                            self.heap[*id].accessors.push((to_str(property), getter.clone(), setter.clone()));
                        }
                        self.stack.push(V::Bool(true));
                        continue;
                    }
                    let (f, this, args) = if is_function_call {
                        // Function.prototype.call(thisObject, args...)
                        let mut args = args.into_iter();
                        let this = args.next().unwrap_or(V::Undefined);
                        (object.clone(), this, args.collect())
                    } else {
                        let (f, this) = self.method_and_this(&object, &name);
                        (f, this, args)
                    };
                    let result = self.call(&f, this, args)?;
                    self.stack.push(result);
                }
                Action::Return => return Ok(Some(self.pop())),
                Action::Enumerate2 => {
                    let object = self.pop();
                    self.stack.push(V::Null);
                    if let V::Obj(id) = object {
                        let keys: Vec<String> = self.heap[id].props.iter().map(|(k, _)| k.clone()).filter(|k| !k.starts_with("__")).collect();
                        for key in keys.into_iter().rev() {
                            self.stack.push(V::Str(key));
                        }
                    }
                }
                Action::Extends => {
                    let superclass = self.pop();
                    let V::Obj(subclass) = self.pop() else { return Err("extends a non-object".into()) };
                    let super_prototype = self.member_of(&superclass, "prototype");
                    let prototype = self.alloc(Object { props: vec![("__proto__".into(), super_prototype), ("__constructor__".into(), superclass)], ..Object::default() });
                    self.set_prop(subclass, "prototype", V::Obj(prototype));
                }
                Action::ImplementsOp => {
                    self.pop();
                    let n = to_num(&self.pop()) as usize;
                    for _ in 0..n {
                        self.pop();
                    }
                }
                other => return Err(format!("unsupported action {other:?}")),
            }
            if let Some(offset) = jump {
                let pos = code.len() - reader.get_ref().len();
                let target = pos as isize + offset as isize;
                if target < 0 || target as usize > code.len() {
                    return Err(format!("jump out of the block to {target}"));
                }
                reader = Reader::new(&code[target as usize..], 8);
            }
        }
        Ok(None)
    }

    fn is_code_function(&self, v: &V) -> bool {
        matches!(v, V::Obj(id) if matches!(self.heap[*id].func, Some(Func::Code { .. })))
    }

    /// What CallMethod calls and on what: a named member of the object, or the object itself.
    fn method_and_this(&self, object: &V, name: &V) -> (V, V) {
        if let V::Obj(id) = object {
            if let Some(super_of) = &self.heap[*id].super_of {
                return match name {
                    V::Undefined => (super_of.constructor.clone(), super_of.this.clone()),
                    V::Str(s) if s.is_empty() => (super_of.constructor.clone(), super_of.this.clone()),
                    other => (self.member_of(object, &to_str(other)), super_of.this.clone()),
                };
            }
        }
        match name {
            V::Undefined => (object.clone(), V::Undefined),
            V::Str(s) if s.is_empty() => (object.clone(), V::Undefined),
            other => (self.member_of(object, &to_str(other)), object.clone()),
        }
    }

    fn arith(&mut self, f: fn(f64, f64) -> f64) {
        let (b, a) = (to_num(&self.pop()), to_num(&self.pop()));
        self.stack.push(V::Num(f(a, b)));
    }

    fn compare(&mut self, f: fn(f64, f64) -> bool) {
        let (b, a) = (to_num(&self.pop()), to_num(&self.pop()));
        self.stack.push(V::Bool(f(a, b)));
    }
}

fn array_push(vm: &mut Vm, this: &V, args: &[V]) -> V {
    let V::Obj(id) = this else { return V::Undefined };
    let mut length = to_num(&vm.get_prop(*id, "length")) as usize;
    for arg in args {
        vm.set_prop(*id, &length.to_string(), arg.clone());
        length += 1;
    }
    vm.set_prop(*id, "length", V::Num(length as f64));
    V::Num(length as f64)
}

fn truthy(v: &V) -> bool {
    match v {
        V::Undefined | V::Null => false,
        V::Bool(b) => *b,
        V::Num(n) => *n != 0.0 && !n.is_nan(),
        V::Str(s) => !s.is_empty(),
        V::Obj(_) => true,
    }
}

fn to_num(v: &V) -> f64 {
    match v {
        V::Num(n) => *n,
        V::Bool(b) => *b as u8 as f64,
        V::Str(s) => s.trim().parse().unwrap_or(f64::NAN),
        _ => f64::NAN,
    }
}

fn to_str(v: &V) -> String {
    match v {
        V::Undefined => "undefined".into(),
        V::Null => "null".into(),
        V::Bool(b) => b.to_string(),
        V::Num(n) if n.fract() == 0.0 && n.abs() < 1e15 => format!("{}", *n as i64),
        V::Num(n) => n.to_string(),
        V::Str(s) => s.clone(),
        V::Obj(_) => "[object Object]".into(),
    }
}

fn loose_equals(a: &V, b: &V) -> bool {
    match (a, b) {
        (V::Undefined | V::Null, V::Undefined | V::Null) => true,
        (V::Str(x), V::Str(y)) => x == y,
        (V::Obj(x), V::Obj(y)) => x == y,
        (V::Obj(_), _) | (_, V::Obj(_)) => false,
        (V::Undefined | V::Null, _) | (_, V::Undefined | V::Null) => false,
        _ => to_num(a) == to_num(b),
    }
}
