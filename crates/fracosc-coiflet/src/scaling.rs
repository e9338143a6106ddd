//! The scaling function φ and its integral φ^f(x) = ∫_0^x φ at dyadic points, exactly (up to
//! rounding) through the two-scale relations, in f64 and in rug.

use rug::Float;

use crate::error::{Error, Result};
use crate::filter::CoifletFilter;
use crate::linalg::{solve_f64, solve_refined};

/// Largest dyadic level `J` of a table (`x = i/2^J`); the point caps below bind first for
/// most orders (`(3N − 1)·2^J + 1` points).
pub const MAX_LEVEL: u32 = 20;
/// Largest number of points of an f64 table (32 MiB of values; e.g. N = 6 up to J = 17).
/// Checked before anything is allocated.
pub const MAX_TABLE_POINTS_F64: u64 = 1 << 22;
/// Largest number of points of a rug table at any precision.
pub const MAX_TABLE_POINTS_MP: u64 = 1 << 22;
/// Largest memory of a rug table's values (256 MiB, counting 32 bytes per `Float` plus its
/// limbs): at high precision fewer than [`MAX_TABLE_POINTS_MP`] points are allowed. Checked
/// before anything is allocated.
pub const MAX_TABLE_BYTES_MP: u64 = 1 << 28;

/// Bytes held by one rug `Float` of `prec` bits.
fn float_bytes(prec: u32) -> u64 {
    32 + 8 * u64::from(prec).div_ceil(64)
}

/// Values at the dyadic points `x_i = i / 2^level`, `i = 0 … (3N − 1)·2^level` (the support).
#[derive(Debug, Clone, PartialEq)]
pub struct DyadicTable<T> {
    level: u32,
    values: Vec<T>,
}

impl<T> DyadicTable<T> {
    /// The level `J`.
    pub fn level(&self) -> u32 {
        self.level
    }
    /// The values; entry `i` belongs to `x = i / 2^J`.
    pub fn values(&self) -> &[T] {
        &self.values
    }
    /// The values, by value.
    pub fn into_values(self) -> Vec<T> {
        self.values
    }
    /// Number of points.
    pub fn len(&self) -> usize {
        self.values.len()
    }
    /// `true` if the table has no points (never for a table built by this crate).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
    /// The abscissa `x_i = i / 2^J` (exact in f64).
    pub fn x(&self, i: usize) -> f64 {
        i as f64 / f64::from(1u32 << self.level)
    }
    /// All abscissae `x_i = i / 2^J`.
    pub fn xs(&self) -> Vec<f64> {
        (0..self.values.len()).map(|i| self.x(i)).collect()
    }
}

fn check_level(level: u32, len: usize, max_points: u64) -> Result<usize> {
    if level > MAX_LEVEL {
        return Err(Error::LevelOutOfRange {
            level,
            max: MAX_LEVEL,
        });
    }
    let points = (len as u64 - 1) * (1u64 << level) + 1;
    if points > max_points {
        return Err(Error::TableTooLarge {
            points,
            max: max_points,
        });
    }
    Ok(points as usize)
}

/// Bordered eigen-system `(M − I) v = 0`, `Σ v = 1` for φ at the interior integers
/// `1 … L−2`, with `M_{ij} = a_{2i−j}`.
fn phi_system<T: Clone>(
    a: &[T],
    zero: &T,
    one: &T,
    sub: impl Fn(&T, &T) -> T,
) -> (Vec<Vec<T>>, Vec<T>) {
    let len = a.len();
    let m = len - 2;
    let mut rows = vec![vec![zero.clone(); m]; m];
    for (r, row) in rows.iter_mut().enumerate() {
        let i = r + 1;
        for (c, e) in row.iter_mut().enumerate() {
            let j = c + 1;
            if 2 * i >= j && 2 * i - j < len {
                *e = a[2 * i - j].clone();
            }
            if i == j {
                *e = sub(e, one);
            }
        }
    }
    rows[m - 1] = vec![one.clone(); m];
    let mut rhs = vec![zero.clone(); m];
    rhs[m - 1] = one.clone();
    (rows, rhs)
}

/// System `(I − ½M) u = c` for φ^f at the interior integers, `c_i = ½ Σ_{k ≤ 2i−L+1} a_k`.
fn integral_system(a: &[f64]) -> (Vec<Vec<f64>>, Vec<f64>) {
    let len = a.len();
    let m = len - 2;
    let mut rows = vec![vec![0.0; m]; m];
    let mut rhs = vec![0.0; m];
    for r in 0..m {
        let i = r + 1;
        for c in 0..m {
            let j = c + 1;
            let mut e = 0.0;
            if 2 * i >= j && 2 * i - j < len {
                e = -0.5 * a[2 * i - j];
            }
            if i == j {
                e += 1.0;
            }
            rows[r][c] = e;
        }
        if 2 * i + 1 >= len {
            rhs[r] = 0.5 * a[..=(2 * i + 1 - len).min(len - 1)].iter().sum::<f64>();
        }
    }
    (rows, rhs)
}

fn integral_system_mp(a: &[Float], prec: u32) -> (Vec<Vec<Float>>, Vec<Float>) {
    let len = a.len();
    let m = len - 2;
    let zero = Float::with_val(prec, 0);
    let mut rows = vec![vec![zero.clone(); m]; m];
    let mut rhs = vec![zero.clone(); m];
    for r in 0..m {
        let i = r + 1;
        for c in 0..m {
            let j = c + 1;
            let mut e = zero.clone();
            if 2 * i >= j && 2 * i - j < len {
                e = Float::with_val(prec, &a[2 * i - j] / -2i32);
            }
            if i == j {
                e += 1u32;
            }
            rows[r][c] = e;
        }
        if 2 * i + 1 >= len {
            let mut s = zero.clone();
            for x in &a[..=(2 * i + 1 - len).min(len - 1)] {
                s += x;
            }
            rhs[r] = s / 2u32;
        }
    }
    (rows, rhs)
}

/// φ and φ^f of a Coiflet in f64: integer values from faer, dyadic values from the
/// two-scale relations, point values at any f64 argument.
#[derive(Debug, Clone)]
pub struct ScalingFunction {
    a: Vec<f64>,
    /// φ(n), n = 0 … L−1.
    phi_int: Vec<f64>,
    /// φ^f(n), n = 0 … L−1.
    phif_int: Vec<f64>,
    /// Prefix sums `Σ_{k<i} a_k`, i = 0 … L.
    prefix: Vec<f64>,
}

impl ScalingFunction {
    /// Builds φ from `filter` (its coefficients rounded to f64).
    ///
    /// `φ(i)`, `i = 1 … 3N−2`: the eigenvector of `[a_{2i−k}]` for eigenvalue 1 normalised to
    /// `Σ φ(i) = 1` (faer LU of the bordered system); `φ^f(i)` from its own two-scale relation
    /// `φ^f(x) = ½ Σ_k a_k φ^f(2x − k)` (with `φ^f = 1` right of the support), a regular linear
    /// system at the integers.
    ///
    /// # Errors
    /// [`Error::Singular`] if a system is numerically singular (not observed).
    ///
    /// # Accuracy
    /// See [`Self::phi_table`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunction};
    /// let f = CoifletFilter::new(2, Family::Standard, Precision::from_bits(64)?)?;
    /// let phi = ScalingFunction::new(&f)?;
    /// let s: f64 = phi.phi_integers().iter().sum();
    /// assert!((s - 1.0).abs() < 1e-15);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. 32 and Eq. a6 (φ^f).
    pub fn new(filter: &CoifletFilter) -> Result<Self> {
        Self::from_coefficients(&filter.coefficients_f64())
    }

    fn from_coefficients(a: &[f64]) -> Result<Self> {
        let len = a.len();
        let (rows, rhs) = phi_system(a, &0.0, &1.0, |x, y| x - y);
        let v = solve_f64(&rows, &rhs).ok_or(Error::Singular("the two-scale eigenvector"))?;
        let mut phi_int = vec![0.0; len];
        phi_int[1..len - 1].copy_from_slice(&v);
        let (rows, rhs) = integral_system(a);
        let u = solve_f64(&rows, &rhs).ok_or(Error::Singular("the phi-integral system"))?;
        let mut phif_int = vec![0.0; len];
        phif_int[1..len - 1].copy_from_slice(&u);
        phif_int[len - 1] = 1.0;
        let mut prefix = vec![0.0; len + 1];
        for k in 0..len {
            prefix[k + 1] = prefix[k] + a[k];
        }
        Ok(Self {
            a: a.to_vec(),
            phi_int,
            phif_int,
            prefix,
        })
    }

    /// Filter length `L = 3N`.
    pub fn filter_len(&self) -> usize {
        self.a.len()
    }

    /// `φ(n)` at the integers `n = 0 … 3N−1`.
    pub fn phi_integers(&self) -> &[f64] {
        &self.phi_int
    }

    /// `φ^f(n) = ∫_0^n φ` at the integers `n = 0 … 3N−1`.
    pub fn phi_integral_integers(&self) -> &[f64] {
        &self.phif_int
    }

    /// φ at `x = i/2^level`, `i = 0 … (3N−1)·2^level`, by the refinement recursion
    /// `φ(x) = Σ_k a_k φ(2x − k)` level by level from the integers.
    ///
    /// # Errors
    /// [`Error::LevelOutOfRange`] for `level > MAX_LEVEL`; [`Error::TableTooLarge`] beyond
    /// `MAX_TABLE_POINTS_F64` points (checked before allocating).
    ///
    /// # Accuracy
    /// Max abs error against `tests/reference/coiflet_tables.json` (25 digits, level 6) is
    /// at most 1e-14 for N = 2, 4, 6 in both families (measured values in `docs/coiflet.md`).
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunction};
    /// let f = CoifletFilter::new(4, Family::Standard, Precision::from_bits(64)?)?;
    /// let t = ScalingFunction::new(&f)?.phi_table(3)?;
    /// assert_eq!(t.len(), 11 * 8 + 1);
    /// // partition of unity at x = 3/8: Σ_k φ(3/8 + k) = 1
    /// let s: f64 = (0..11).map(|k| t.values()[3 + 8 * k]).sum();
    /// assert!((s - 1.0).abs() < 1e-14);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. 32.
    pub fn phi_table(&self, level: u32) -> Result<DyadicTable<f64>> {
        let points = check_level(level, self.a.len(), MAX_TABLE_POINTS_F64)?;
        Ok(DyadicTable {
            level,
            values: refine_f64(&self.a, &self.phi_int, level, points, false),
        })
    }

    /// `φ^f(x) = ∫_0^x φ` at `x = i/2^level`, by the refinement relation
    /// `φ^f(x) = ½ Σ_k a_k φ^f(2x − k)` (`φ^f = 0` left of 0, `1` right of `3N − 1`).
    ///
    /// # Errors
    /// As [`Self::phi_table`].
    ///
    /// # Accuracy
    /// As [`Self::phi_table`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunction};
    /// let f = CoifletFilter::new(2, Family::Paper, Precision::from_bits(64)?)?;
    /// let t = ScalingFunction::new(&f)?.phi_integral_table(4)?;
    /// assert!((t.values()[t.len() - 1] - 1.0).abs() < 1e-15);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. a6 (φ^f).
    pub fn phi_integral_table(&self, level: u32) -> Result<DyadicTable<f64>> {
        let points = check_level(level, self.a.len(), MAX_TABLE_POINTS_F64)?;
        Ok(DyadicTable {
            level,
            values: refine_f64(&self.a, &self.phif_int, level, points, true),
        })
    }

    /// `(φ(x + n), φ^f(x + n))` for `n = 0 … 3N−2` at `x ∈ [0, 1)`, exactly for the dyadic
    /// number `x` (every f64 is one): with the binary digits `x = 0.d_1 d_2 … d_p`,
    /// `v(x) = T_{d_1} ⋯ T_{d_p} v(0)`, `(T_d)_{nm} = a_{2n+d−m}`, and the affine analogue for φ^f.
    fn vectors_at(&self, x: f64, want_phi: bool) -> (Vec<f64>, Vec<f64>) {
        let len = self.a.len();
        let mut digits = Vec::new();
        let mut y = x;
        while y > 0.0 {
            y *= 2.0;
            let d = usize::from(y >= 1.0);
            y -= d as f64;
            digits.push(d);
        }
        let mut v: Vec<f64> = self.phi_int[..len - 1].to_vec();
        let mut w: Vec<f64> = self.phif_int[..len - 1].to_vec();
        let mut nv = vec![0.0; len - 1];
        let mut nw = vec![0.0; len - 1];
        for &d in digits.iter().rev() {
            for n in 0..len - 1 {
                let mut sv = 0.0;
                let mut sw = 0.0;
                let top = 2 * n + d;
                let range = top.saturating_sub(len - 1)..=top.min(len - 2);
                if want_phi {
                    for m in range {
                        let c = self.a[top - m];
                        sv += c * v[m];
                        sw += c * w[m];
                    }
                } else {
                    for m in range {
                        sw += self.a[top - m] * w[m];
                    }
                }
                if top + 1 >= len {
                    let kmax = top + 1 - len;
                    sw += self.prefix[kmax.min(len - 1) + 1];
                }
                nv[n] = sv;
                nw[n] = 0.5 * sw;
            }
            std::mem::swap(&mut v, &mut nv);
            std::mem::swap(&mut w, &mut nw);
        }
        (v, w)
    }

    /// φ(x) at any finite x, exact for the dyadic rational x up to rounding (every f64 is
    /// dyadic); `0` outside `(0, 3N − 1)`.
    ///
    /// # Errors
    /// [`Error::BadArgument`] for NaN or infinite `x`.
    ///
    /// # Accuracy
    /// Agrees with the level-6 reference tables to the same 1e-14 as [`Self::phi_table`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunction};
    /// let f = CoifletFilter::new(6, Family::Standard, Precision::from_bits(64)?)?;
    /// let phi = ScalingFunction::new(&f)?;
    /// let t = phi.phi_table(5)?;
    /// assert!((phi.phi(t.x(77))? - t.values()[77]).abs() < 1e-14);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. 32.
    pub fn phi(&self, x: f64) -> Result<f64> {
        let (n0, y) = self.split(x)?;
        match n0 {
            None => Ok(0.0),
            Some(n0) => Ok(self.vectors_at(y, true).0[n0]),
        }
    }

    /// φ^f(x) = ∫_0^x φ at any finite x (0 left of the support, 1 right of it), exact for
    /// the dyadic x up to rounding.
    ///
    /// # Errors
    /// [`Error::BadArgument`] for NaN or infinite `x`.
    ///
    /// # Accuracy
    /// As [`Self::phi`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunction};
    /// let f = CoifletFilter::new(2, Family::Standard, Precision::from_bits(64)?)?;
    /// let phi = ScalingFunction::new(&f)?;
    /// assert_eq!(phi.phi_integral(-1.0)?, 0.0);
    /// assert_eq!(phi.phi_integral(7.5)?, 1.0);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. a6.
    pub fn phi_integral(&self, x: f64) -> Result<f64> {
        if x.is_finite() && x >= (self.a.len() - 1) as f64 {
            return Ok(1.0);
        }
        let (n0, y) = self.split(x)?;
        match n0 {
            None => Ok(0.0),
            Some(n0) => Ok(self.vectors_at(y, false).1[n0]),
        }
    }

    /// `φ^f(r + n)` for `n = 0 … 3N−2` at `r ∈ [0, 1)`.
    pub(crate) fn integral_vector(&self, r: f64) -> Vec<f64> {
        self.vectors_at(r, false).1
    }

    fn split(&self, x: f64) -> Result<(Option<usize>, f64)> {
        if !x.is_finite() {
            return Err(Error::BadArgument {
                name: "x",
                value: x,
                allowed: "finite",
            });
        }
        if x <= 0.0 || x >= (self.a.len() - 1) as f64 {
            return Ok((None, 0.0));
        }
        let n0 = x.floor();
        Ok((Some(n0 as usize), x - n0))
    }
}

/// Level-by-level refinement in one array of `points` entries: level-`l` values sit at
/// multiples of `2^(J−l)`.
fn refine_f64(a: &[f64], ints: &[f64], level: u32, points: usize, integral: bool) -> Vec<f64> {
    let len = a.len();
    let mut tab = vec![0.0; points];
    let full = 1usize << level;
    for (n, v) in ints.iter().enumerate() {
        tab[n * full] = *v;
    }
    let mut prefix = vec![0.0; len + 1];
    for k in 0..len {
        prefix[k + 1] = prefix[k] + a[k];
    }
    for l in 1..=level {
        let stride = 1usize << (level - l);
        let half = 1usize << (l - 1); // 2^(l−1): one unit at level l−1
        let top = (len - 1) * half; // last index at level l−1
        let mut m = 1;
        while m * stride < points {
            // value at x = m / 2^l: Σ_k a_k f((m − k·2^(l−1)) / 2^(l−1))
            let mut s = 0.0;
            let kmin = if m > top { (m - top).div_ceil(half) } else { 0 };
            let kmax = (m / half).min(len - 1);
            for k in kmin..=kmax {
                let p = m - k * half;
                s += a[k] * tab[p * 2 * stride];
            }
            if integral {
                if kmin > 0 {
                    s += prefix[kmin];
                }
                s *= 0.5;
            }
            tab[m * stride] = s;
            m += 2;
        }
    }
    tab
}

fn refine_mp(
    a: &[Float],
    ints: &[Float],
    level: u32,
    points: usize,
    integral: bool,
    prec: u32,
) -> Vec<Float> {
    let len = a.len();
    let mut tab = vec![Float::new(prec); points];
    let full = 1usize << level;
    for (n, v) in ints.iter().enumerate() {
        tab[n * full] = Float::with_val(prec, v);
    }
    let mut prefix = vec![Float::with_val(prec, 0); len + 1];
    for k in 0..len {
        prefix[k + 1] = Float::with_val(prec, &prefix[k] + &a[k]);
    }
    for l in 1..=level {
        let stride = 1usize << (level - l);
        let half = 1usize << (l - 1);
        let top = (len - 1) * half;
        let mut m = 1;
        while m * stride < points {
            let mut s = Float::with_val(prec, 0);
            let kmin = if m > top { (m - top).div_ceil(half) } else { 0 };
            let kmax = (m / half).min(len - 1);
            for k in kmin..=kmax {
                let p = m - k * half;
                s += &a[k] * &tab[p * 2 * stride];
            }
            if integral {
                if kmin > 0 {
                    s += &prefix[kmin];
                }
                s /= 2u32;
            }
            tab[m * stride] = s;
            m += 2;
        }
    }
    tab
}

/// φ and φ^f of a Coiflet in rug: integer values from faer's f64 solution refined in rug
/// (mixed-precision iterative refinement), dyadic tables by the two-scale relations.
#[derive(Debug, Clone)]
pub struct ScalingFunctionMp {
    a: Vec<Float>,
    prec: u32,
    phi_int: Vec<Float>,
    phif_int: Vec<Float>,
}

impl ScalingFunctionMp {
    /// Builds φ from `filter` at the filter's precision (plus 32 guard bits internally).
    ///
    /// # Errors
    /// [`Error::Singular`] if a system is singular (not observed).
    ///
    /// # Accuracy
    /// See [`Self::phi_table`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunctionMp};
    /// let f = CoifletFilter::new(2, Family::Standard, Precision::from_digits(40)?)?;
    /// let phi = ScalingFunctionMp::new(&f)?;
    /// let s = phi.phi_integers().iter().fold(rug::Float::with_val(200, 0), |s, v| s + v);
    /// assert!((s - 1u32).abs() < 1e-38);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. 32 and Eq. a6.
    pub fn new(filter: &CoifletFilter) -> Result<Self> {
        let prec = filter.precision().bits() + 32;
        let a: Vec<Float> = filter
            .coefficients()
            .iter()
            .map(|x| Float::with_val(prec, x))
            .collect();
        let len = a.len();
        let zero = Float::with_val(prec, 0);
        let one = Float::with_val(prec, 1);
        let (rows, rhs) = phi_system(&a, &zero, &one, |x, y| Float::with_val(prec, x - y));
        let v =
            solve_refined(&rows, &rhs, prec).ok_or(Error::Singular("the two-scale eigenvector"))?;
        let mut phi_int = vec![zero.clone(); len];
        for (i, x) in v.into_iter().enumerate() {
            phi_int[i + 1] = x;
        }
        let (rows, rhs) = integral_system_mp(&a, prec);
        let u =
            solve_refined(&rows, &rhs, prec).ok_or(Error::Singular("the phi-integral system"))?;
        let mut phif_int = vec![zero; len];
        for (i, x) in u.into_iter().enumerate() {
            phif_int[i + 1] = x;
        }
        phif_int[len - 1] = one;
        Ok(Self {
            a,
            prec,
            phi_int,
            phif_int,
        })
    }

    /// Largest number of points of a table at this precision: [`MAX_TABLE_POINTS_MP`], or
    /// fewer where [`MAX_TABLE_BYTES_MP`] binds.
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunctionMp, MAX_TABLE_POINTS_MP};
    /// let f = CoifletFilter::new(2, Family::Standard, Precision::from_digits(30)?)?;
    /// assert_eq!(ScalingFunctionMp::new(&f)?.max_points(), MAX_TABLE_POINTS_MP);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    pub fn max_points(&self) -> u64 {
        MAX_TABLE_POINTS_MP.min(MAX_TABLE_BYTES_MP / float_bytes(self.prec))
    }

    /// `φ(n)`, `n = 0 … 3N−1`.
    pub fn phi_integers(&self) -> &[Float] {
        &self.phi_int
    }

    /// `φ^f(n)`, `n = 0 … 3N−1`.
    pub fn phi_integral_integers(&self) -> &[Float] {
        &self.phif_int
    }

    /// φ at `x = i/2^level` over the support (see [`ScalingFunction::phi_table`]), in rug.
    ///
    /// # Errors
    /// [`Error::LevelOutOfRange`] for `level > MAX_LEVEL`; [`Error::TableTooLarge`] beyond
    /// [`Self::max_points`] points (checked before allocating).
    ///
    /// # Accuracy
    /// From a 40-digit filter: max abs error against the 25-digit reference tables below
    /// 1e-24 (N = 2, 4, 6, both families; see `docs/coiflet.md`).
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunctionMp};
    /// let f = CoifletFilter::new(2, Family::Standard, Precision::from_digits(30)?)?;
    /// let t = ScalingFunctionMp::new(&f)?.phi_table(2)?;
    /// assert_eq!(t.len(), 21);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. 32.
    pub fn phi_table(&self, level: u32) -> Result<DyadicTable<Float>> {
        let points = check_level(level, self.a.len(), self.max_points())?;
        Ok(DyadicTable {
            level,
            values: refine_mp(&self.a, &self.phi_int, level, points, false, self.prec),
        })
    }

    /// φ^f at `x = i/2^level` over the support (see [`ScalingFunction::phi_integral_table`]),
    /// in rug.
    ///
    /// # Errors
    /// As [`Self::phi_table`].
    ///
    /// # Accuracy
    /// As [`Self::phi_table`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, ScalingFunctionMp};
    /// let f = CoifletFilter::new(4, Family::Paper, Precision::from_digits(30)?)?;
    /// let t = ScalingFunctionMp::new(&f)?.phi_integral_table(1)?;
    /// assert_eq!(t.values()[0], 0);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. a6.
    pub fn phi_integral_table(&self, level: u32) -> Result<DyadicTable<Float>> {
        let points = check_level(level, self.a.len(), self.max_points())?;
        Ok(DyadicTable {
            level,
            values: refine_mp(&self.a, &self.phif_int, level, points, true, self.prec),
        })
    }
}
