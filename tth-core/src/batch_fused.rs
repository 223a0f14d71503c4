//! The batched forward pass in one sweep over tiles of units by streams: each tile is summed
//! in registers from the inputs, its units' corrections are added while it is still there,
//! and it is written once.
//!
//! This machine completes about one 64-byte load a cycle and two fused multiply-adds, and the
//! product alone already needs ten loads (four input vectors, six weights) per 24 of them; the
//! corrections need two loads per multiplication (an input and an activation of `t-1`), so
//! their loads are what they cost. Here the units with the most corrections share tiles, and
//! each tile's corrections go in steps that load an input once for every row of the tile that
//! reads it next (see [`ForwardPlan`]): the input loads of the corrections fall from one per
//! multiplication to about one per tile row group, and the product's own sums never leave the
//! registers before they are corrected.
//!
//! The pass overwrites the activations of `t-1` in place (one buffer of state, not two in
//! turn): a unit's old value is read by the corrections of the unit it modifies, which the
//! plan puts in an earlier tile or the same one, before the unit's own tile writes it.
//!
//! Each stream still gets the one-stream step's arithmetic: with faer's kernel a chain of fused
//! multiply-adds from zero over the inputs in order (what faer's matrix-vector product
//! computes for each row), with the loop kernel a multiplication then an addition per input;
//! then each correction a multiplication then an addition, in the modifiers' order (a step
//! adds at most one correction to a row, and a row's steps come in its modifiers' order). The
//! tile's shape changes which values share an instruction, never what a value is.

use crate::matrix::Matrix;
use crate::network::Modifier;
use pulp::{Simd, WithSimd};

/// Units summed together in a tile: five rows of four vectors with AVX-512 (20 sums, with the
/// four input vectors, a weight and a product beside them in its 32 registers; six rows
/// measured slower, the compiler then loads the inputs again for each row), of two vectors in
/// AVX2's 16.
const ROWS: usize = 5;

/// Marks a row of a tile that a step of corrections leaves alone.
const NONE: u32 = u32::MAX;

/// One step of a tile's corrections: the input `from` of every stream, loaded once, times
/// the activation at `t-1` of unit `prev[r]`, added to the tile's row `r` (where not [`NONE`]).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Step {
    from: u32,
    prev: [u32; ROWS],
}

/// The order of the sweep, found again only when the network's modifiers change: the units in
/// tiles of [`ROWS`], those with the most corrections together, each unit after the one it
/// modifies, and each tile's corrections as steps that share an input between rows (each
/// row's in the network's order).
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct ForwardPlan {
    /// The network's modifiers as last seen, and the number of units.
    seen: Vec<Modifier>,
    units: usize,
    /// The modifiers sorted by the unit they modify, each unit's in the network's order, and
    /// where each unit's start (one entry more than units).
    by_unit: Vec<Modifier>,
    starts: Vec<u32>,
    /// The units in the sweep's order: whole tiles of [`ROWS`], then the rest one by one
    /// (each a group of its own).
    order: Vec<u32>,
    /// The groups' steps, and where each group's start (one entry more than groups).
    steps: Vec<Step>,
    step_starts: Vec<u32>,
    /// Scratch: how many of each row's corrections are placed in steps.
    done: [usize; ROWS],
    /// Scratch: whether a unit modifies a weight (it is read by another unit's corrections).
    has_parent: Vec<bool>,
}

impl ForwardPlan {
    /// Makes the plan for these modifiers over `units` units, unless it is made already.
    /// Allocates only when it is made (when the modifiers change: growth, which allocates).
    pub(crate) fn update(&mut self, modifiers: &[Modifier], units: usize) {
        if self.units == units && self.seen == modifiers && self.order.len() == units {
            return;
        }
        self.seen.clear();
        self.seen.extend_from_slice(modifiers);
        self.units = units;
        self.sort_by_unit();
        // The activations are overwritten in place, so a unit's old value must be read (by
        // the unit it modifies) before its own tile writes it: a unit comes after the unit it
        // modifies, or in its tile. Tile after tile, the units a tile's corrections read
        // come at once after it, so that their old values' lines are read shortly before
        // their tiles overwrite them (a percent or two, docs/benchmarks.md).
        self.has_parent.clear();
        self.has_parent.resize(units, false);
        for md in &self.seen {
            self.has_parent[md.row as usize] = true;
        }
        let mut roots: Vec<u32> = (0..units as u32)
            .filter(|&u| !self.has_parent[u as usize])
            .collect();
        self.by_corrections(&mut roots);
        let mut order = Vec::with_capacity(units);
        self.place(&roots, &mut order);
        debug_assert_eq!(order.len(), units);
        self.order = order;
        self.steps.clear();
        self.step_starts.clear();
        self.step_starts.push(0);
        let tiles = units / ROWS;
        for g in 0..tiles + units % ROWS {
            let rows = if g < tiles {
                g * ROWS..(g + 1) * ROWS
            } else {
                let at = tiles * ROWS + (g - tiles);
                at..at + 1
            };
            self.plan_group(rows);
            self.step_starts.push(self.steps.len() as u32);
        }
    }

    /// The steps of the group of units `order[rows]`: each step takes the input of the first
    /// row's next correction, and every row whose next correction reads that input.
    fn plan_group(&mut self, rows: std::ops::Range<usize>) {
        let n = rows.len();
        self.done = [0; ROWS];
        loop {
            let next = |p: &Self, r: usize| {
                let m = p.of(p.order[rows.start + r] as usize);
                m.get(p.done[r]).copied()
            };
            let Some(from) = (0..n).find_map(|r| next(self, r)).map(|md| md.from) else {
                return;
            };
            let mut step = Step {
                from,
                prev: [NONE; ROWS],
            };
            for r in 0..n {
                if let Some(md) = next(self, r).filter(|md| md.from == from) {
                    step.prev[r] = md.row;
                    self.done[r] += 1;
                }
            }
            self.steps.push(step);
        }
    }

    /// Appends `units` to the sweep's order [`ROWS`] at a time, each group followed at once
    /// by the units its corrections read, placed the same way (depth first: as deep as the
    /// network is high).
    fn place(&self, units: &[u32], order: &mut Vec<u32>) {
        for group in units.chunks(ROWS) {
            order.extend_from_slice(group);
            let mut read: Vec<u32> = group
                .iter()
                .flat_map(|&u| self.of(u as usize).iter().map(|md| md.row))
                .collect();
            self.by_corrections(&mut read);
            self.place(&read, order);
        }
    }

    /// Most corrections first, ties in row order: units that share inputs share tiles.
    fn by_corrections(&self, units: &mut [u32]) {
        let count = |u: u32| self.starts[u as usize + 1] - self.starts[u as usize];
        units.sort_unstable_by_key(|&u| (std::cmp::Reverse(count(u)), u));
    }

    /// The modifiers of `unit`, in the network's order.
    fn of(&self, unit: usize) -> &[Modifier] {
        &self.by_unit[self.starts[unit] as usize..self.starts[unit + 1] as usize]
    }

    /// The steps of group `g`.
    fn steps_of(&self, g: usize) -> &[Step] {
        &self.steps[self.step_starts[g] as usize..self.step_starts[g + 1] as usize]
    }

    /// A counting sort of the modifiers by the unit they modify (stable).
    fn sort_by_unit(&mut self) {
        let units = self.units;
        self.starts.clear();
        self.starts.resize(units + 1, 0);
        for md in &self.seen {
            self.starts[md.to as usize + 1] += 1;
        }
        for u in 0..units {
            self.starts[u + 1] += self.starts[u];
        }
        self.by_unit.clear();
        self.by_unit.extend_from_slice(&self.seen);
        // `starts[u]` is the next free place of unit `u` while placing, then moves back.
        for md in &self.seen {
            let at = &mut self.starts[md.to as usize];
            self.by_unit[*at as usize] = *md;
            *at += 1;
        }
        for u in (0..units).rev() {
            self.starts[u + 1] = self.starts[u];
        }
        self.starts[0] = 0;
    }
}

/// `act = W x`, then `act[to] += x[from] * prev[row]` for every modifier, over all streams,
/// in place: `prev` is what `act` holds before the pass (see [`ForwardPlan`]'s order).
pub(crate) struct FusedForward<'a> {
    /// Units x inputs, column-major.
    pub weights: &'a Matrix,
    /// Inputs x streams, row-major.
    pub x: &'a [f64],
    /// Units x streams, row-major: the activations at `t-1`, overwritten by those at `t`.
    pub act: &'a mut [f64],
    pub streams: usize,

    pub plan: &'a ForwardPlan,
    /// Fused multiply-adds (faer's kernel) or a multiplication then an addition (the loop's).
    pub fused: bool,
}

impl FusedForward<'_> {
    /// Units `rows` (group `g`) of streams `k0..k0 + V * lanes`: the sums, the corrections,
    /// then one write.
    #[inline(always)]
    fn tile<S: Simd, const R: usize, const V: usize, const FMA: bool>(
        &mut self,
        simd: S,
        g: usize,
        rows: &[u32; R],
        k0: usize,
    ) {
        let b = self.streams;
        let span = V * S::F64_LANES;
        let rows = rows.map(|u| u as usize);
        let zero = simd.splat_f64s(0.0);
        let mut acc = [[zero; V]; R];
        for j in 0..self.weights.ncols() {
            let (xs, _) = S::as_simd_f64s(&self.x[j * b + k0..j * b + k0 + span]);
            let col = self.weights.col(j);
            for (acc, &u) in acc.iter_mut().zip(&rows) {
                let w = simd.splat_f64s(col[u]);
                for (a, &x) in acc.iter_mut().zip(xs) {
                    *a = if FMA {
                        simd.mul_add_f64s(w, x, *a)
                    } else {
                        simd.add_f64s(*a, simd.mul_f64s(x, w))
                    };
                }
            }
        }
        for step in self.plan.steps_of(g) {
            let from = step.from as usize * b + k0;
            let (xs, _) = S::as_simd_f64s(&self.x[from..from + span]);
            let xs: [S::f64s; V] = std::array::from_fn(|v| xs[v]);
            if step.prev[..R].iter().all(|&p| p != NONE) {
                // Every row: no branch between the uses of the inputs, which stay in registers.
                for (acc, &p) in acc.iter_mut().zip(&step.prev) {
                    self.add_products(simd, acc, &xs, p as usize * b + k0);
                }
            } else {
                for (acc, &p) in acc.iter_mut().zip(&step.prev) {
                    if p != NONE {
                        self.add_products(simd, acc, &xs, p as usize * b + k0);
                    }
                }
            }
        }
        for (acc, &u) in acc.iter().zip(&rows) {
            let at = u * b + k0;
            let (out, _) = S::as_mut_simd_f64s(&mut self.act[at..at + span]);
            for (o, &a) in out.iter_mut().zip(acc) {
                *o = a;
            }
        }
    }

    /// `acc += xs * prev[at..]`, a multiplication then an addition per value.
    #[inline(always)]
    fn add_products<S: Simd, const V: usize>(
        &self,
        simd: S,
        acc: &mut [S::f64s; V],
        xs: &[S::f64s; V],
        at: usize,
    ) {
        let (ls, _) = S::as_simd_f64s(&self.act[at..at + V * S::F64_LANES]);
        for ((a, &x), &l) in acc.iter_mut().zip(xs).zip(ls) {
            *a = simd.add_f64s(*a, simd.mul_f64s(x, l));
        }
    }

    /// Streams `k0..k0 + V * lanes` of every unit, in the plan's order.
    #[inline(always)]
    fn rows<S: Simd, const V: usize, const FMA: bool>(&mut self, simd: S, k0: usize) {
        let plan = self.plan;
        let (tiles, singles) = plan.order.as_chunks::<ROWS>();
        for (g, rows) in tiles.iter().enumerate() {
            self.tile::<S, ROWS, V, FMA>(simd, g, rows, k0);
        }
        for (g, &u) in singles.iter().enumerate() {
            self.tile::<S, 1, V, FMA>(simd, tiles.len() + g, &[u], k0);
        }
    }

    /// Stream `k` alone (the last ones, fewer than a vector), in the plan's order.
    fn stream<const FMA: bool>(&mut self, k: usize) {
        let b = self.streams;
        for &unit in &self.plan.order {
            let unit = unit as usize;
            let mut a = 0.0f64;
            for j in 0..self.weights.ncols() {
                let (w, x) = (self.weights.get(unit, j), self.x[j * b + k]);
                a = if FMA { w.mul_add(x, a) } else { a + x * w };
            }
            for md in self.plan.of(unit) {
                a += self.x[md.from as usize * b + k] * self.act[md.row as usize * b + k];
            }
            self.act[unit * b + k] = a;
        }
    }

    /// Every stream: blocks of `V` vectors, then of one, then single streams.
    #[inline(always)]
    fn sweep<S: Simd, const V: usize, const FMA: bool>(&mut self, simd: S) {
        let (b, lanes) = (self.streams, S::F64_LANES);
        let mut k0 = 0;
        while k0 + V * lanes <= b {
            self.rows::<S, V, FMA>(simd, k0);
            k0 += V * lanes;
        }
        while k0 + lanes <= b {
            self.rows::<S, 1, FMA>(simd, k0);
            k0 += lanes;
        }
        for k in k0..b {
            self.stream::<FMA>(k);
        }
    }

    #[inline(always)]
    fn run<S: Simd, const FMA: bool>(&mut self, simd: S) {
        if S::F64_LANES >= 8 {
            self.sweep::<S, 4, FMA>(simd);
        } else {
            self.sweep::<S, 2, FMA>(simd);
        }
    }
}

impl WithSimd for FusedForward<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(mut self, simd: S) {
        if self.fused {
            self.run::<S, true>(simd);
        } else {
            self.run::<S, false>(simd);
        }
    }
}
