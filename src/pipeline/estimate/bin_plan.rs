//! Which sensor pairs every bin of an estimate combines, worked out once
//! per estimate, and the row each bin's first pass fills: what the
//! bin-by-bin pass (`bins.rs`) and the four-bin one (`groups.rs`) share.

use super::Layout;
use super::response::{ResponsePlan, response_plan};

/// A bin's row in pass one holds, per channel, these.
pub(super) const ROW: usize = 5;
pub(super) const THREE: usize = 0;
pub(super) const TWO: usize = 1;
pub(super) const THREE_PROD: usize = 2;
pub(super) const MULTI: usize = 3;
pub(super) const MULTI_PROD: usize = 4;

/// Which sensors every bin of an estimate combines, worked out once.
pub(super) struct BinPlan {
    /// Per sensor and channel, the pairs of other sensors for Sleeman's.
    pub(super) three_pairs: Vec<Vec<Vec<(usize, usize)>>>,
    /// Per sensor, the pairs of other sensors for the multi-axis noise.
    pub(super) multi_pairs: Vec<Vec<(usize, usize)>>,
    /// The distinct pairs (offset j, offset k, channels) whose `S_kj^-1`
    /// the multi-axis noises use, and per sensor and pair its index here.
    pub(super) inverses: Vec<(usize, usize, usize)>,
    pub(super) inverse_of: Vec<Vec<usize>>,
    /// Per sensor and channel, the channel of the one other sensor that
    /// has it, for Holcomb's two-sensor bound (None with none or several).
    pub(super) two_sensor: Vec<Vec<Option<usize>>>,
    /// Per channel, whether its sensor has a multi-axis noise.
    pub(super) has_multi: Vec<bool>,
    pub(super) responses: Vec<Option<ResponsePlan>>,
}

impl BinPlan {
    pub(super) fn new(layout: &Layout) -> Self {
        Self::among(layout, None)
    }

    /// The plan of the sensor triples `(i, j, k)` (j < k the others) that
    /// `triples` allows, or of every one; with a filter, no two-sensor
    /// bounds (the caller makes those from the pairs' own segments).
    pub(super) fn among(
        layout: &Layout,
        triples: Option<&dyn Fn(usize, usize, usize) -> bool>,
    ) -> Self {
        let keep = |i: usize, pairs: Vec<(usize, usize)>| -> Vec<(usize, usize)> {
            match triples {
                Some(ok) => pairs.into_iter().filter(|&(j, k)| ok(i, j, k)).collect(),
                None => pairs,
            }
        };
        let three_pairs = (layout.sensors.iter().enumerate())
            .map(|(i, s)| {
                (0..s.channels.len())
                    .map(|c| keep(i, layout.other_pairs(i, |o| o.channels.len() > c)))
                    .collect()
            })
            .collect();
        let multi_pairs: Vec<Vec<(usize, usize)>> = (0..layout.sensors.len())
            .map(|i| keep(i, layout.multi_axis_pairs(i)))
            .collect();
        let mut inverses: Vec<(usize, usize, usize)> = Vec::new();
        let inverse_of = (multi_pairs.iter().enumerate())
            .map(|(i, pairs)| {
                let n = layout.sensors[i].channels.len();
                (pairs.iter())
                    .map(|&(j, l)| {
                        let key = (layout.sensors[j].offset, layout.sensors[l].offset, n);
                        match inverses.iter().position(|&x| x == key) {
                            Some(x) => x,
                            None => {
                                inverses.push(key);
                                inverses.len() - 1
                            }
                        }
                    })
                    .collect()
            })
            .collect();
        let has_multi = (layout.sensors.iter().zip(&multi_pairs))
            .flat_map(|(s, p)| std::iter::repeat_n(!p.is_empty(), s.channels.len()))
            .collect();
        let two_sensor = (layout.sensors.iter().enumerate())
            .map(|(i, s)| {
                (0..s.channels.len())
                    .map(|c| {
                        let mut with = (0..layout.sensors.len())
                            .filter(|&o| o != i && layout.sensors[o].channels.len() > c);
                        match (with.next(), with.next(), triples) {
                            (Some(o), None, None) => Some(layout.sensors[o].offset + c),
                            _ => None,
                        }
                    })
                    .collect()
            })
            .collect();
        BinPlan {
            two_sensor,
            three_pairs,
            multi_pairs,
            inverses,
            inverse_of,
            has_multi,
            responses: (0..layout.sensors.len())
                .map(|i| {
                    let p = response_plan(layout, i)?;
                    let Some(ok) = triples else { return Some(p) };
                    if p.pair_only {
                        return None;
                    }
                    let sensor_at = |offset: usize| {
                        layout
                            .sensors
                            .iter()
                            .position(|s| s.offset == offset)
                            .unwrap()
                    };
                    let thirds: Vec<usize> = (p.thirds.iter().copied())
                        .filter(|&o| ok(i, 0, sensor_at(o)))
                        .collect();
                    (!thirds.is_empty()).then_some(ResponsePlan { thirds, ..p })
                })
                .collect(),
        }
    }

    /// A measure of an estimate's work over `bins` bins: the sensor-pair
    /// terms of each.
    pub(super) fn work(&self, bins: usize) -> usize {
        let per_bin: usize = (self.three_pairs.iter().flatten())
            .chain(&self.multi_pairs)
            .map(|p| p.len())
            .sum();
        bins * per_bin
    }
}
