//! Structure changes during a network's life: new input units (new sensors), new output units
//! (new actions), and removing high-level units.
//!
//! Every change goes through one rebuild that maps old rows and columns to new ones, so the
//! weights, growth statistics, deferred changes, the modifier tables, activations and the input
//! history always stay in step. New weights start at zero and their statistics at zero (as in a
//! freshly built network), so no existing output changes when a unit is added.

use crate::error::{Result, TthError};
use crate::matrix::Matrix;
use crate::network::{Modifier, NO_UNIT, Tth};
use crate::unit::{InputId, Node, NodeId, NodeKind};

/// Where a row of the rebuilt network comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum RowSource {
    /// The old row with this index.
    Old(usize),
    /// A new output unit with zero weights.
    NewOutput,
}

impl Tth {
    /// Adds an input unit (a new sensor) and returns it. It goes after the existing inputs and
    /// before the bias, if any; its weights into every unit start at zero, so every output stays
    /// exactly what it was until the new input is active and learning moves those weights.
    /// `config().inputs` grows by one; inputs of later steps must have the new length.
    pub fn add_input(&mut self) -> InputId {
        let col = self.config.inputs;
        let rows = (0..self.nodes.len()).map(RowSource::Old).collect();
        self.rebuild(rows, Some(col));
        self.config.inputs += 1;
        InputId(col as u32)
    }

    /// Adds an output unit (a new action or prediction) and returns it. Its weights start at
    /// zero, so it outputs 0 until it learns; no existing output changes. It takes the row after
    /// the existing outputs, so the high-level units move one row up and the paper's numbering
    /// (inputs, then outputs, then high-level units) still holds. `config().outputs` grows by one.
    pub fn add_output(&mut self) -> NodeId {
        let m = self.output_rows.len();
        let mut rows: Vec<RowSource> = (0..m).map(RowSource::Old).collect();
        rows.push(RowSource::NewOutput);
        rows.extend((m..self.nodes.len()).map(RowSource::Old));
        self.rebuild(rows, None);
        self.config.outputs += 1;
        NodeId(m as u32)
    }

    /// The units stacked on `unit`'s incoming weights, recursively: the units that removing
    /// `unit` takes with it. In row order; excludes `unit` itself.
    pub fn units_above(&self, unit: NodeId) -> Vec<NodeId> {
        let mut doomed = vec![false; self.nodes.len()];
        doomed[unit.0 as usize] = true;
        // A unit is always created after the unit whose weight it modifies, so one pass in row
        // order sees every parent before its children.
        for md in &self.modifiers {
            if doomed[md.to as usize] {
                doomed[md.row as usize] = true;
            }
        }
        (unit.0 as usize + 1..self.nodes.len())
            .filter(|&r| doomed[r])
            .map(|r| NodeId(r as u32))
            .collect()
    }

    /// Removes the high-level unit `unit` together with every unit above it (the units on its
    /// own incoming weights, recursively: they would feed a weight that no longer exists). The
    /// weight it modified keeps its value and is free for a new unit; its growth statistics are
    /// kept. Returns the removed units in their old numbering, `unit` first. Rows above the
    /// removed ones move down, so `NodeId`s taken before the call may name other units after it.
    ///
    /// Errors if `unit` is not a high-level unit of this network (outputs are never removed).
    pub fn remove_unit(&mut self, unit: NodeId) -> Result<Vec<NodeId>> {
        let r = unit.0 as usize;
        match self.nodes.get(r) {
            Some(Node {
                kind: NodeKind::HighLevel { .. },
                ..
            }) => {}
            Some(_) => {
                return Err(TthError::UnknownUnit(format!(
                    "unit {}: an output unit cannot be removed",
                    self.unit_number(unit)
                )));
            }
            None => {
                return Err(TthError::UnknownUnit(format!(
                    "unit {}",
                    self.unit_number(unit)
                )));
            }
        }
        let mut removed = vec![unit];
        removed.extend(self.units_above(unit));
        let rows = (0..self.nodes.len())
            .filter(|&i| !removed.contains(&NodeId(i as u32)))
            .map(RowSource::Old)
            .collect();
        self.rebuild(rows, None);
        Ok(removed)
    }

    /// Rebuilds every per-unit and per-weight table for the new rows and, if `new_col` is set,
    /// a zero input column inserted at that index. Old rows keep their relative order, so row
    /// order stays a valid bottom-up (creation) order.
    fn rebuild(&mut self, rows: Vec<RowSource>, new_col: Option<usize>) {
        let old_width = self.input_width();
        let width = old_width + usize::from(new_col.is_some());
        let (nodes, new_outputs) = self.moved_nodes(&rows, new_col);
        self.carry_tables(&rows, old_width, width, new_col);
        self.nodes = nodes;
        self.index_units(width, new_outputs);
        self.reset_step_tables(new_col);
    }

    /// The units of the new rows (an old unit's link pointing at its parent's new row and
    /// its input's new column; a new output numbered after the others), and the new number
    /// of outputs.
    fn moved_nodes(&self, rows: &[RowSource], new_col: Option<usize>) -> (Vec<Node>, u32) {
        let mut row_of = vec![NO_UNIT; self.nodes.len()];
        for (new, src) in rows.iter().enumerate() {
            if let RowSource::Old(old) = *src {
                row_of[old] = new as u32;
            }
        }
        let old_outputs = self.output_rows.len() as u32;
        let mut new_outputs = old_outputs;
        let nodes: Vec<Node> = rows
            .iter()
            .map(|src| match *src {
                RowSource::Old(old) => {
                    let mut node = self.nodes[old];
                    if let NodeKind::HighLevel { link } = &mut node.kind {
                        link.to = NodeId(row_of[link.to.0 as usize]);
                        link.from = InputId(shifted(link.from.0, new_col));
                        debug_assert!(link.to.0 != NO_UNIT, "a unit kept without its parent");
                    }
                    node
                }
                RowSource::NewOutput => {
                    new_outputs += 1;
                    Node {
                        kind: NodeKind::Output {
                            index: new_outputs - 1,
                        },
                        height: 0,
                    }
                }
            })
            .collect();
        (nodes, new_outputs)
    }

    /// The weights, their statistics, the pending changes and the activations carried to the
    /// new rows and columns (zero where new).
    fn carry_tables(
        &mut self,
        rows: &[RowSource],
        old_width: usize,
        width: usize,
        new_col: Option<usize>,
    ) {
        let remap = |m: &Matrix| {
            let mut out = Matrix::zeros(rows.len(), width);
            for (new, src) in rows.iter().enumerate() {
                if let RowSource::Old(old) = *src {
                    for j in 0..old_width {
                        *out.get_mut(new, shifted(j as u32, new_col) as usize) = m.get(old, j);
                    }
                }
            }
            out
        };
        self.weights = remap(&self.weights);
        self.mean = remap(&self.mean);
        self.mabs = remap(&self.mabs);
        self.pending = self.pending.as_ref().map(remap);
        let carry = |v: &[f64]| -> Vec<f64> {
            rows.iter()
                .map(|src| match *src {
                    RowSource::Old(old) => v[old],
                    RowSource::NewOutput => 0.0,
                })
                .collect()
        };
        self.act = carry(&self.act);
        self.prev = carry(&self.prev);
    }

    /// The output rows and the modifier tables, found again from the units.
    fn index_units(&mut self, width: usize, new_outputs: u32) {
        self.modifiers.clear();
        self.modifier_of = vec![NO_UNIT; self.nodes.len() * width];
        self.output_rows = vec![0; new_outputs as usize];
        for (row, node) in self.nodes.iter().enumerate() {
            match node.kind {
                NodeKind::Output { index } => self.output_rows[index as usize] = row as u32,
                NodeKind::HighLevel { link } => {
                    self.modifier_of[link.to.0 as usize * width + link.from.0 as usize] =
                        row as u32;
                    self.modifiers.push(Modifier {
                        row: row as u32,
                        to: link.to.0,
                        from: link.from.0,
                    });
                }
            }
        }
    }

    /// The outputs, the per-unit tables of a step and the input history sized for the new
    /// units (a new input column inserted into the history too).
    fn reset_step_tables(&mut self, new_col: Option<usize>) {
        self.out = self
            .output_rows
            .iter()
            .map(|&r| self.act[r as usize])
            .collect();
        self.delta = vec![0.0; self.nodes.len()];
        self.step_scale = vec![0.0; self.nodes.len()];
        self.source_slot = vec![0; self.nodes.len()];
        if let Some(c) = new_col {
            self.history.insert_column(c);
        }
        self.max_height = self.nodes.iter().map(|n| n.height).max().unwrap_or(0);
        self.history
            .set_depth(self.max_height as usize + self.config.max_lag + 1);
    }

    /// Checks that every table agrees with the units and the configuration. A network built
    /// and changed through its methods always passes; a decoded checkpoint is checked with this
    /// before use, so a damaged one is refused instead of panicking later.
    pub(crate) fn check_shape(&self) -> std::result::Result<(), String> {
        self.check_table_sizes()?;
        self.check_units()?;
        self.check_finite_state()
    }

    /// Every table has as many entries as there are units, columns and outputs, and the
    /// history is deep enough for the units.
    fn check_table_sizes(&self) -> std::result::Result<(), String> {
        let (rows, width) = (self.nodes.len(), self.config.input_width());
        let same = |what: &str, got: usize, want: usize| {
            if got == want {
                Ok(())
            } else {
                Err(format!("{what} has {got} entries, expected {want}"))
            }
        };
        for (what, m) in [
            ("weights", &self.weights),
            ("mean", &self.mean),
            ("mabs", &self.mabs),
        ] {
            same(&format!("{what} rows"), m.nrows(), rows)?;
            same(&format!("{what} columns"), m.ncols(), width)?;
        }
        if let Some(p) = &self.pending {
            same("pending rows", p.nrows(), rows)?;
            same("pending columns", p.ncols(), width)?;
        }
        same("outputs", self.output_rows.len(), self.config.outputs)?;
        same("output values", self.out.len(), self.config.outputs)?;
        let cells = rows
            .checked_mul(width)
            .ok_or("the weight table's size overflows")?;
        same("modifier table", self.modifier_of.len(), cells)?;
        for (what, len) in [
            ("activations", self.act.len()),
            ("previous activations", self.prev.len()),
            ("deltas", self.delta.len()),
            ("step scales", self.step_scale.len()),
            ("source slots", self.source_slot.len()),
        ] {
            same(what, len, rows)?;
        }
        if !self.history.is_coherent() {
            return Err("the input history is incoherent".into());
        }
        same("input history width", self.history.width(), width)?;
        let depth = self.max_height as usize + self.config.max_lag + 1;
        if self.history.depth() < depth {
            return Err(format!(
                "input history keeps {} steps, units need {depth}",
                self.history.depth()
            ));
        }
        Ok(())
    }

    /// The output rows point at outputs, every high-level unit sits one above the unit it
    /// feeds on a weight that exists, and the modifier tables list each exactly once.
    fn check_units(&self) -> std::result::Result<(), String> {
        let (rows, width) = (self.nodes.len(), self.config.input_width());
        let same = |what: &str, got: usize, want: usize| {
            if got == want {
                Ok(())
            } else {
                Err(format!("{what} has {got} entries, expected {want}"))
            }
        };
        for (k, &r) in self.output_rows.iter().enumerate() {
            match self.nodes.get(r as usize).map(|n| n.kind) {
                Some(NodeKind::Output { index }) if index as usize == k => {}
                _ => return Err(format!("output {k} points at row {r}, not an output")),
            }
        }
        let mut seen = 0;
        for (row, node) in self.nodes.iter().enumerate() {
            if node.height > self.max_height {
                return Err(format!("row {row} is higher than the recorded maximum"));
            }
            if matches!(node.kind, NodeKind::Output { .. }) && node.height != 0 {
                return Err(format!("output row {row} has a height"));
            }
            if let NodeKind::HighLevel { link } = node.kind {
                let (to, from) = (link.to.0 as usize, link.from.0 as usize);
                if to >= row || from >= width {
                    return Err(format!("row {row} modifies a weight that cannot exist"));
                }
                if self.nodes[to].height.checked_add(1) != Some(node.height) {
                    return Err(format!("row {row} has the wrong height"));
                }
                let md = self.modifiers.get(seen);
                if self.modifier_of[to * width + from] != row as u32
                    || md
                        != Some(&Modifier {
                            row: row as u32,
                            to: to as u32,
                            from: from as u32,
                        })
                {
                    return Err(format!("row {row} is missing from the modifier tables"));
                }
                seen += 1;
            }
        }
        same("modifiers", self.modifiers.len(), seen)?;
        same("output units", rows - seen, self.config.outputs)?;
        let marked = self.modifier_of.iter().filter(|&&m| m != NO_UNIT).count();
        same("marked weights", marked, seen)
    }

    /// Every number of the state is finite: a NaN or infinite weight, statistic or activation
    /// in a decoded network is damage (training never leaves one: it stops as diverged).
    fn check_finite_state(&self) -> std::result::Result<(), String> {
        let mut matrices = vec![
            ("weights", &self.weights),
            ("growth statistics", &self.mean),
            ("growth statistics", &self.mabs),
        ];
        if let Some(p) = &self.pending {
            matrices.push(("deferred weight changes", p));
        }
        for (what, m) in matrices {
            if !m.all_finite() {
                return Err(format!("the {what} hold a non-finite value"));
            }
        }
        for (what, values) in [
            ("activations", &self.act),
            ("previous activations", &self.prev),
            ("outputs", &self.out),
            ("deltas", &self.delta),
        ] {
            if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                return Err(format!("the {what} hold a non-finite value at {i}"));
            }
        }
        Ok(())
    }
}

/// Where input column `j` lands when a column is inserted at `new_col`.
fn shifted(j: u32, new_col: Option<usize>) -> u32 {
    match new_col {
        Some(c) if j as usize >= c => j + 1,
        _ => j,
    }
}

#[cfg(test)]
mod tests {
    use crate::config::TthConfig;
    use crate::unit::{InputId, Link, NodeId};

    fn link(to: u32, from: u32) -> Link {
        Link {
            to: NodeId(to),
            from: InputId(from),
        }
    }

    #[test]
    fn removing_a_unit_takes_the_units_above_it() {
        let mut net = TthConfig::default().build().unwrap();
        let a = net.add_unit(link(0, 1)).unwrap(); // row 4
        let b = net.add_unit(link(a.0, 2)).unwrap(); // row 5, on a's weight
        let c = net.add_unit(link(1, 0)).unwrap(); // row 6
        let d = net.add_unit(link(b.0, 3)).unwrap(); // row 7, on b's weight
        assert_eq!(net.units_above(a), vec![b, d]);
        assert_eq!(net.remove_unit(a).unwrap(), vec![a, b, d]);
        assert_eq!(net.high_level_units(), 1);
        assert_eq!(net.modifier(link(1, 0)), Some(NodeId(4)));
        assert_eq!(net.modifier(link(0, 1)), None);
        assert_eq!(net.max_height(), 1);
        net.check_shape().unwrap();
        let _ = c;
        assert!(net.remove_unit(NodeId(0)).is_err());
        assert!(net.remove_unit(NodeId(9)).is_err());
    }

    #[test]
    fn new_input_goes_before_the_bias() {
        let mut net = TthConfig {
            bias: Some(1.0),
            ..TthConfig::default()
        }
        .build()
        .unwrap();
        net.set_weight(link(0, 4), 0.25).unwrap(); // the bias weight
        net.add_unit(link(0, 4)).unwrap();
        assert_eq!(net.add_input(), InputId(4));
        assert_eq!(net.config().inputs, 5);
        assert_eq!(net.weight(link(0, 5)), 0.25);
        assert_eq!(net.modifier(link(0, 5)), Some(NodeId(4)));
        assert_eq!(net.weight(link(0, 4)), 0.0);
        net.check_shape().unwrap();
    }

    #[test]
    fn deferred_changes_follow_their_weights() {
        let mut plain = TthConfig::default().build().unwrap();
        plain.add_unit(link(1, 0)).unwrap();
        plain.defer_updates();
        for (x, t) in [(0, 1), (2, 2), (0, 3)] {
            let mut input = [0.0; 4];
            input[x] = 1.0;
            plain.step(&input).unwrap();
            let mut target = [0.0; 4];
            target[t] = 1.0;
            plain.learn_targets(&target).unwrap();
        }
        let mut grown = plain.clone();
        grown.add_output();
        grown.add_input();
        grown.check_shape().unwrap();
        plain.learn_online().unwrap();
        grown.learn_online().unwrap();
        // Rows: outputs 0..4 stay, the new output is row 4, the unit moves from row 4 to 5.
        for (old, new) in [(0, 0), (1, 1), (2, 2), (3, 3), (4, 5)] {
            for j in 0..4 {
                assert_eq!(plain.weight(link(old, j)), grown.weight(link(new, j)));
            }
            assert_eq!(grown.weight(link(new, 4)), 0.0);
        }
        assert!(
            plain.weight(link(3, 0)) != 0.0,
            "the deferred change was applied"
        );
        assert_eq!((0..5).map(|j| grown.weight(link(4, j))).sum::<f64>(), 0.0);
    }
}
