//! A per-thread memo of f64 functions of one f64 argument, keyed by the argument's bits.
//!
//! The f64 Mittag-Leffler methods evaluate 1/Γ at the same arguments (α k + β, β − α γ − α k,
//! …) for every point of a batch with fixed α, β, γ. A small direct-mapped table per thread
//! returns the value computed the first time, so the results are bit-identical to computing
//! them again; only the time changes. A slot holds one argument; a colliding argument
//! replaces it.

use std::cell::RefCell;
use std::thread::LocalKey;

/// Number of slots (a power of two).
const SLOTS: usize = 1 << 10;
/// The key of an empty slot: a NaN bit pattern (NaN arguments bypass the memo).
const EMPTY: u64 = 0x7ff8_0000_dead_beef;

/// A direct-mapped table of `N = SLOTS` (argument bits, value) pairs.
pub(crate) struct Table<V> {
    keys: Vec<u64>,
    vals: Vec<V>,
}

impl<V: Copy + Default> Table<V> {
    /// An empty table.
    pub(crate) fn new() -> Self {
        Table {
            keys: vec![EMPTY; SLOTS],
            vals: vec![V::default(); SLOTS],
        }
    }
}

/// The slot of an argument's bits (Fibonacci hashing).
fn slot(bits: u64) -> usize {
    (bits.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> (64 - SLOTS.trailing_zeros())) as usize
}

/// `f(x)`, from the thread's table `key` when it holds `x`, otherwise computed and stored.
/// `f` may use other tables; if the table is in use (a re-entrant call) `f(x)` is returned
/// without storing it.
pub(crate) fn get<V: Copy + Default + 'static>(
    key: &'static LocalKey<RefCell<Table<V>>>,
    x: f64,
    f: impl FnOnce(f64) -> V,
) -> V {
    if x.is_nan() {
        return f(x);
    }
    let bits = x.to_bits();
    let i = slot(bits);
    let hit = key.with(|t| {
        t.try_borrow()
            .ok()
            .and_then(|t| (t.keys[i] == bits).then(|| t.vals[i]))
    });
    if let Some(v) = hit {
        return v;
    }
    let v = f(x);
    key.with(|t| {
        if let Ok(mut t) = t.try_borrow_mut() {
            t.keys[i] = bits;
            t.vals[i] = v;
        }
    });
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    thread_local! {
        static SQ: RefCell<Table<f64>> = RefCell::new(Table::new());
    }

    #[test]
    fn returns_the_function_value_for_hits_misses_and_collisions() {
        // many more arguments than slots: every value must still be f(x)
        let f = |x: f64| x.mul_add(x, 1.0).sqrt();
        for round in 0..3 {
            for k in 0..5000 {
                let x = f64::from(k) * 0.37 - 100.0 + f64::from(round);
                assert_eq!(get(&SQ, x, f).to_bits(), f(x).to_bits(), "{x}");
            }
        }
        assert!(get(&SQ, f64::NAN, f).is_nan());
        // a key equal to the empty marker's bits cannot arise: it is a NaN
        assert!(f64::from_bits(EMPTY).is_nan());
    }
}
