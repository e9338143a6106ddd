//! The parsed expression: a flat list of parts in evaluation order (every part after the
//! parts it uses), so that evaluation and differentiation are loops, never recursions.

use crate::error::Error;

/// Which names a value may use besides numbers, `pi`, `e` and the functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Syntax {
    variable: bool,
    complex: bool,
}

impl Syntax {
    /// A real constant (numeric flags: `pi/4`, `1e-3`, `sqrt(2)/2`).
    pub const CONSTANT: Syntax = Syntax {
        variable: false,
        complex: false,
    };
    /// A real formula in the variable `t` (forces: `exp(-6*t)`).
    pub const FORMULA: Syntax = Syntax {
        variable: true,
        complex: false,
    };
    /// A complex constant with the imaginary unit `i` and imaginary literals (`-3+4i`, `2i`).
    pub const COMPLEX: Syntax = Syntax {
        variable: false,
        complex: true,
    };

    /// Whether `t` is allowed.
    pub fn allows_variable(self) -> bool {
        self.variable
    }

    /// Whether `i` and imaginary literals are allowed.
    pub fn allows_complex(self) -> bool {
        self.complex
    }

    /// The names allowed, for messages.
    pub(crate) fn allowed(self) -> &'static str {
        match (self.variable, self.complex) {
            (false, false) => {
                "the constants pi and e and the functions exp ln log10 sqrt abs sin cos tan sinh cosh tanh heaviside step min max if"
            }
            (true, false) => {
                "the variable t, the constants pi and e and the functions exp ln log10 sqrt abs sin cos tan sinh cosh tanh heaviside step min max if"
            }
            (false, true) => {
                "the imaginary unit i, the constants pi and e and the functions exp ln log10 sqrt abs sin cos tan sinh cosh tanh heaviside step min max if"
            }
            (true, true) => {
                "the variable t, the imaginary unit i, the constants pi and e and the functions exp ln log10 sqrt abs sin cos tan sinh cosh tanh heaviside step min max if"
            }
        }
    }
}

/// The functions of the grammar.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Func {
    /// `exp(x) = e^x`
    Exp,
    /// natural logarithm `ln(x)`
    Ln,
    /// decimal logarithm `log10(x)`
    Log10,
    /// `sqrt(x)`
    Sqrt,
    /// `abs(x) = |x|`
    Abs,
    /// `sin(x)`
    Sin,
    /// `cos(x)`
    Cos,
    /// `tan(x)`
    Tan,
    /// `sinh(x)`
    Sinh,
    /// `cosh(x)`
    Cosh,
    /// `tanh(x)`
    Tanh,
    /// `heaviside(x)` (also written `step(x)`): 1 for `x ≥ 0` (so 1 at `x = 0` and at
    /// `x = -0`), 0 for `x < 0`.
    Heaviside,
}

impl Func {
    /// Every function, in the documented order.
    pub const ALL: [Func; 12] = [
        Func::Exp,
        Func::Ln,
        Func::Log10,
        Func::Sqrt,
        Func::Abs,
        Func::Sin,
        Func::Cos,
        Func::Tan,
        Func::Sinh,
        Func::Cosh,
        Func::Tanh,
        Func::Heaviside,
    ];

    /// The function's name as written.
    ///
    /// # Examples
    /// ```
    /// assert_eq!(fracosc_expr::Func::Log10.name(), "log10");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Func::Exp => "exp",
            Func::Ln => "ln",
            Func::Log10 => "log10",
            Func::Sqrt => "sqrt",
            Func::Abs => "abs",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Sinh => "sinh",
            Func::Cosh => "cosh",
            Func::Tanh => "tanh",
            Func::Heaviside => "heaviside",
        }
    }

    /// The function with this name, if any (`step` is a second name of
    /// [`Func::Heaviside`]).
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::Func;
    /// assert_eq!(Func::from_name("sqrt"), Some(Func::Sqrt));
    /// assert_eq!(Func::from_name("step"), Some(Func::Heaviside));
    /// assert_eq!(Func::from_name("log"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Func> {
        if name == "step" {
            return Some(Func::Heaviside);
        }
        Func::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// A comparison operator: `<`, `<=`, `>`, `>=`, `==`, `!=`; its value is 1 when it holds and
/// 0 when it does not.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum CmpOp {
    /// `a < b`
    Lt,
    /// `a <= b`
    Le,
    /// `a > b`
    Gt,
    /// `a >= b`
    Ge,
    /// `a == b`
    Eq,
    /// `a != b`
    Ne,
}

impl CmpOp {
    /// The operator as written.
    pub(crate) fn symbol(self) -> &'static str {
        match self {
            CmpOp::Lt => "<",
            CmpOp::Le => "<=",
            CmpOp::Gt => ">",
            CmpOp::Ge => ">=",
            CmpOp::Eq => "==",
            CmpOp::Ne => "!=",
        }
    }

    /// Whether `ord` (the order of `a` against `b`) satisfies the operator.
    pub(crate) fn holds(self, ord: std::cmp::Ordering) -> bool {
        use std::cmp::Ordering::{Equal, Greater, Less};
        match self {
            CmpOp::Lt => ord == Less,
            CmpOp::Le => ord != Greater,
            CmpOp::Gt => ord == Greater,
            CmpOp::Ge => ord != Less,
            CmpOp::Eq => ord == Equal,
            CmpOp::Ne => ord != Equal,
        }
    }
}

/// One part of an expression; children are indices of earlier parts.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Node {
    /// A decimal literal as written and its correctly rounded f64 value.
    Lit {
        text: Box<str>,
        value: f64,
    },
    /// A small integer made by differentiation.
    Int(i32),
    Pi,
    E,
    /// The variable `t`.
    T,
    /// The imaginary unit.
    I,
    Neg(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Div(usize, usize),
    Pow(usize, usize),
    Call(Func, usize),
    /// sign(x) ∈ {−1, 0, 1}, made by differentiating `abs`.
    Sign(usize),
    /// `a op b`: 1 or 0.
    Cmp(CmpOp, usize, usize),
    /// `a && b`: 1 when both are non-zero, else 0.
    And(usize, usize),
    /// `a || b`: 1 when either is non-zero, else 0.
    Or(usize, usize),
    Min(usize, usize),
    Max(usize, usize),
    /// `if(c, a, b)`: `a` when `c ≠ 0`, `b` when `c = 0`.
    If(usize, usize, usize),
}

impl Node {
    /// The parts this part uses.
    pub(crate) fn children(&self) -> [Option<usize>; 3] {
        match *self {
            Node::Lit { .. } | Node::Int(_) | Node::Pi | Node::E | Node::T | Node::I => {
                [None, None, None]
            }
            Node::Neg(a) | Node::Call(_, a) | Node::Sign(a) => [Some(a), None, None],
            Node::Add(a, b)
            | Node::Sub(a, b)
            | Node::Mul(a, b)
            | Node::Div(a, b)
            | Node::Pow(a, b)
            | Node::Cmp(_, a, b)
            | Node::And(a, b)
            | Node::Or(a, b)
            | Node::Min(a, b)
            | Node::Max(a, b) => [Some(a), Some(b), None],
            Node::If(c, a, b) => [Some(c), Some(a), Some(b)],
        }
    }

    /// Whether the part switches (jumps or has a kink) where an argument crosses zero.
    pub(crate) fn switches(&self) -> bool {
        matches!(
            self,
            Node::Call(Func::Heaviside | Func::Abs, _)
                | Node::Sign(_)
                | Node::Cmp(..)
                | Node::And(..)
                | Node::Or(..)
                | Node::Min(..)
                | Node::Max(..)
                | Node::If(..)
        )
    }

    fn remap(&self, map: &[usize]) -> Node {
        match self {
            Node::Neg(a) => Node::Neg(map[*a]),
            Node::Call(f, a) => Node::Call(*f, map[*a]),
            Node::Sign(a) => Node::Sign(map[*a]),
            Node::Add(a, b) => Node::Add(map[*a], map[*b]),
            Node::Sub(a, b) => Node::Sub(map[*a], map[*b]),
            Node::Mul(a, b) => Node::Mul(map[*a], map[*b]),
            Node::Div(a, b) => Node::Div(map[*a], map[*b]),
            Node::Pow(a, b) => Node::Pow(map[*a], map[*b]),
            Node::Cmp(op, a, b) => Node::Cmp(*op, map[*a], map[*b]),
            Node::And(a, b) => Node::And(map[*a], map[*b]),
            Node::Or(a, b) => Node::Or(map[*a], map[*b]),
            Node::Min(a, b) => Node::Min(map[*a], map[*b]),
            Node::Max(a, b) => Node::Max(map[*a], map[*b]),
            Node::If(c, a, b) => Node::If(map[*c], map[*a], map[*b]),
            leaf => leaf.clone(),
        }
    }
}

/// A parsed expression, ready to evaluate in f64 or arbitrary precision and to differentiate.
///
/// Build it with [`crate::parse`]; the part list is never empty and its last part is the
/// value of the whole expression.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub(crate) nodes: Vec<Node>,
    /// Whether each part depends on `t`.
    pub(crate) varies: Vec<bool>,
    /// f64 values of the parts that do not depend on `t` (NaN for the others).
    pub(crate) consts: Vec<f64>,
    pub(crate) uses_t: bool,
    pub(crate) uses_i: bool,
    /// Whether a part decides a branch (comparison, heaviside, if, sign, min, max, abs).
    pub(crate) switches: bool,
}

impl Expr {
    /// Builds an expression from parts in evaluation order, keeping only the parts the last
    /// one uses.
    pub(crate) fn from_nodes(nodes: Vec<Node>) -> Result<Expr, Error> {
        let n = nodes.len();
        if n == 0 {
            return Err(Error::Empty);
        }
        // Keep the parts reachable from the root (children always come first).
        let mut keep = vec![false; n];
        keep[n - 1] = true;
        for i in (0..n).rev() {
            if keep[i] {
                for c in nodes[i].children().into_iter().flatten() {
                    keep[c] = true;
                }
            }
        }
        let mut map = vec![usize::MAX; n];
        let mut out = Vec::with_capacity(n);
        for (i, node) in nodes.iter().enumerate() {
            if keep[i] {
                map[i] = out.len();
                out.push(node.remap(&map));
            }
        }
        let mut varies = Vec::with_capacity(out.len());
        let mut uses_i = false;
        for node in &out {
            let v =
                matches!(node, Node::T) || node.children().into_iter().flatten().any(|c| varies[c]);
            uses_i |= matches!(node, Node::I);
            varies.push(v);
        }
        let uses_t = varies.last().copied().unwrap_or(false);
        let switches = out.iter().any(Node::switches);
        let mut e = Expr {
            nodes: out,
            varies,
            consts: Vec::new(),
            uses_t,
            uses_i,
            switches,
        };
        e.consts = crate::eval::constant_parts(&e);
        Ok(e)
    }

    /// Whether the expression uses the variable `t`.
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Syntax, parse};
    /// assert!(parse("exp(-6*t)", Syntax::FORMULA)?.uses_variable());
    /// assert!(!parse("2*pi", Syntax::FORMULA)?.uses_variable());
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn uses_variable(&self) -> bool {
        self.uses_t
    }

    /// Whether the expression is piecewise: it uses `heaviside`/`step`, `if`, `min`, `max`,
    /// `abs`, a comparison or `&&`/`||`, so that it (or its derivative) may jump or have a kink
    /// where [`Expr::breakpoints`] says.
    ///
    /// # Examples
    /// ```
    /// use fracosc_expr::{Syntax, parse};
    /// assert!(parse("8*(t<=1)", Syntax::FORMULA)?.is_piecewise());
    /// assert!(!parse("sin(t)", Syntax::FORMULA)?.is_piecewise());
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn is_piecewise(&self) -> bool {
        self.switches
    }

    /// Whether the expression uses the imaginary unit (`i` or a literal such as `4i`).
    pub fn is_complex(&self) -> bool {
        self.uses_i
    }

    /// The number of parts (literals, names, operations) after sharing.
    ///
    /// # Examples
    /// ```
    /// let e = fracosc_expr::parse("2*t+1", fracosc_expr::Syntax::FORMULA)?;
    /// assert_eq!(e.node_count(), 5);
    /// # Ok::<(), fracosc_expr::Error>(())
    /// ```
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    pub(crate) fn root(&self) -> usize {
        self.nodes.len() - 1
    }
}
