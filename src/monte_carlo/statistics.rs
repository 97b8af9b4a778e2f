//! What a Monte Carlo study says: the 5, 50 and 95 % percentiles (and the mean) of
//! every characteristic, the rank correlation of each drawn factor with each
//! characteristic, the envelope of the tracks, and for the trials the probability of
//! passing each criterion. All of them are over the completed samples only: a sample
//! that failed or fell short of its maneuver ([`super::failures`]) is no value.

use super::{Judged, MonteCarlo};
use crate::characteristics::Characteristic;
use crate::trials::Criterion;

/// The percentile `p` (0..=100) of sorted `values`, linear between the closest ranks
/// (the definition of Hyndman and Fan's type 7, that of most spreadsheets).
pub fn percentile(sorted: &[f64], p: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let rank = (p / 100.0).clamp(0.0, 1.0) * last as f64;
    let below = rank.floor() as usize;
    let above = (below + 1).min(last);
    let fraction = rank - below as f64;
    Some(sorted[below] + fraction * (sorted[above] - sorted[below]))
}

/// The ranks of `values` (1 = the smallest), ties sharing their mean rank.
fn ranks(values: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let mut out = vec![0.0; values.len()];
    let mut start = 0;
    while start < order.len() {
        let mut end = start + 1;
        while end < order.len() && values[order[end]] == values[order[start]] {
            end += 1;
        }
        let mean_rank = 0.5 * (start + end - 1) as f64 + 1.0;
        for &i in &order[start..end] {
            out[i] = mean_rank;
        }
        start = end;
    }
    out
}

/// Pearson's correlation of two series; None if either has no spread.
fn pearson(a: &[f64], b: &[f64]) -> Option<f64> {
    let n = a.len() as f64;
    if a.len() < 2 || a.len() != b.len() {
        return None;
    }
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += (x - ma) * (y - mb);
        aa += (x - ma) * (x - ma);
        bb += (y - mb) * (y - mb);
    }
    (aa > 0.0 && bb > 0.0).then(|| ab / (aa * bb).sqrt())
}

/// Spearman's rank correlation: Pearson's of the ranks.
pub fn spearman(a: &[f64], b: &[f64]) -> Option<f64> {
    pearson(&ranks(a), &ranks(b))
}

/// A characteristic's spread over the samples that reach it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spread {
    pub characteristic: Characteristic,
    pub nominal: Option<f64>,
    /// Samples that reached it.
    pub count: usize,
    pub mean: f64,
    pub p5: f64,
    pub p50: f64,
    pub p95: f64,
}

/// The mean and the 5, 50 and 95 % percentiles of some values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Percentiles {
    pub count: usize,
    pub mean: f64,
    pub p5: f64,
    pub p50: f64,
    pub p95: f64,
}

impl Percentiles {
    /// None for no values.
    pub fn of(mut values: Vec<f64>) -> Option<Self> {
        values.sort_by(f64::total_cmp);
        let count = values.len();
        Some(Self {
            count,
            mean: (count > 0).then(|| values.iter().sum::<f64>() / count as f64)?,
            p5: percentile(&values, 5.0)?,
            p50: percentile(&values, 50.0)?,
            p95: percentile(&values, 95.0)?,
        })
    }
}

/// How often one MSC.137 criterion held over the samples of a trials study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassRate {
    pub criterion: Criterion,
    /// The verdict with the file's values.
    pub nominal: Option<Judged>,
    /// The criterion's value over the samples that reach it, in its unit.
    pub value: Option<Percentiles>,
    /// Samples whose trials ran and on which it held.
    pub passed: usize,
    /// Samples whose trials ran (a failed sample has no verdict and is not counted; a
    /// sample that ran but never reached the value counts as failing, as in
    /// [`crate::trials::Verdict::judge`]).
    pub judged: usize,
}

impl PassRate {
    /// passed / judged; None if no sample was judged.
    pub fn probability(&self) -> Option<f64> {
        (self.judged > 0).then(|| self.passed as f64 / self.judged as f64)
    }
}

/// The band of the tracks: at each time, the median position and the 5 % and 95 %
/// positions across the median track (offsets along its normal, to starboard of its
/// direction positive).
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    pub median: Vec<[f64; 2]>,
    /// The 5 % and 95 % edges, as positions.
    pub low: Vec<[f64; 2]>,
    pub high: Vec<[f64; 2]>,
}

impl MonteCarlo {
    /// The values of characteristic `index` over the samples that reach it.
    pub fn values_of(&self, index: usize) -> Vec<f64> {
        self.samples
            .iter()
            .filter_map(|s| {
                s.outcome
                    .as_ref()
                    .ok()?
                    .characteristics
                    .get(index)
                    .copied()
                    .flatten()
            })
            .collect()
    }

    /// Every characteristic's spread; None for one no sample reaches.
    pub fn spreads(&self) -> Vec<Option<Spread>> {
        (0..self.characteristics.len())
            .map(|index| {
                let p = Percentiles::of(self.values_of(index))?;
                Some(Spread {
                    characteristic: self.characteristics[index],
                    nominal: self.nominal.characteristics.get(index).copied().flatten(),
                    count: p.count,
                    mean: p.mean,
                    p5: p.p5,
                    p50: p.p50,
                    p95: p.p95,
                })
            })
            .collect()
    }

    /// The verdicts on criterion `index` of [`MonteCarlo::criteria`] over the samples
    /// whose trials ran.
    pub fn judged(&self, index: usize) -> Vec<Judged> {
        self.samples
            .iter()
            .filter_map(|s| s.outcome.as_ref().ok()?.criteria.get(index).copied())
            .collect()
    }

    /// For each of [`MonteCarlo::criteria`], the spread of its value and the fraction
    /// of samples that pass it; empty for a maneuver's study.
    pub fn pass_rates(&self) -> Vec<PassRate> {
        self.criteria
            .iter()
            .enumerate()
            .map(|(index, &criterion)| {
                let judged = self.judged(index);
                PassRate {
                    criterion,
                    nominal: self.nominal.criteria.get(index).copied(),
                    value: Percentiles::of(judged.iter().filter_map(|j| j.value).collect()),
                    passed: judged.iter().filter(|j| j.pass).count(),
                    judged: judged.len(),
                }
            })
            .collect()
    }

    /// Spearman's correlation of each drawn factor (rows, [`MonteCarlo::factors`])
    /// with each characteristic (columns), over the samples that reach it; None where
    /// a series has no spread, or the factor scales only coefficients at 0. Against the
    /// factor rather than the value, its sign agrees with the elasticity's for
    /// negative coefficients too.
    pub fn rank_correlations(&self) -> Vec<Vec<Option<f64>>> {
        (0..self.factors.len())
            .map(|f| {
                let moves = self.factors[f]
                    .members
                    .iter()
                    .any(|&m| self.coefficients.get(m).is_some_and(|c| c.nominal != 0.0));
                (0..self.characteristics.len())
                    .map(|k| {
                        if !moves {
                            return None;
                        }
                        let (drawn, reached): (Vec<f64>, Vec<f64>) = self
                            .samples
                            .iter()
                            .filter_map(|s| {
                                let value = s
                                    .outcome
                                    .as_ref()
                                    .ok()?
                                    .characteristics
                                    .get(k)
                                    .copied()
                                    .flatten()?;
                                Some((*s.factors.get(f)?, value))
                            })
                            .unzip();
                        spearman(&drawn, &reached)
                    })
                    .collect()
            })
            .collect()
    }

    /// The tracks' envelope at each time of [`MonteCarlo::times`] that at least a
    /// tenth of the samples (and two) still reach.
    pub fn envelope(&self) -> Envelope {
        let tracks: Vec<&Vec<[f64; 2]>> = self
            .samples
            .iter()
            .filter_map(|s| s.outcome.as_ref().ok().map(|o| &o.track))
            .collect();
        let needed = (tracks.len() / 10).max(2);
        let mut envelope = Envelope {
            median: Vec::new(),
            low: Vec::new(),
            high: Vec::new(),
        };
        for k in 0..self.times.len() {
            let points: Vec<[f64; 2]> = tracks.iter().filter_map(|t| t.get(k).copied()).collect();
            if points.len() < needed {
                break;
            }
            let median_of = |axis: usize| {
                let mut values: Vec<f64> = points.iter().map(|p| p[axis]).collect();
                values.sort_by(f64::total_cmp);
                percentile(&values, 50.0).unwrap_or(f64::NAN)
            };
            envelope.median.push([median_of(0), median_of(1)]);
        }
        // The normal of the median track from its neighbours; offsets across it.
        let n = envelope.median.len();
        for k in 0..n {
            let (a, b) = (
                envelope.median[k.saturating_sub(1)],
                envelope.median[(k + 1).min(n - 1)],
            );
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let length = dx.hypot(dy);
            // With x0 north and y0 east, the normal to starboard of (dx, dy) is (-dy, dx).
            let normal = if length > 0.0 {
                [-dy / length, dx / length]
            } else {
                [0.0, 1.0]
            };
            let centre = envelope.median[k];
            let mut offsets: Vec<f64> = tracks
                .iter()
                .filter_map(|t| t.get(k))
                .map(|p| (p[0] - centre[0]) * normal[0] + (p[1] - centre[1]) * normal[1])
                .collect();
            offsets.sort_by(f64::total_cmp);
            let at = |p: f64| {
                let offset = percentile(&offsets, p).unwrap_or(0.0);
                [
                    centre[0] + offset * normal[0],
                    centre[1] + offset * normal[1],
                ]
            };
            envelope.low.push(at(5.0));
            envelope.high.push(at(95.0));
        }
        envelope
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_interpolate_between_ranks() {
        let values = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&values, 50.0), Some(3.0));
        assert_eq!(percentile(&values, 0.0), Some(1.0));
        assert_eq!(percentile(&values, 100.0), Some(5.0));
        assert_eq!(percentile(&values, 5.0), Some(1.2));
        assert_eq!(percentile(&values, 95.0), Some(4.8));
        assert_eq!(percentile(&[7.0], 95.0), Some(7.0));
        assert_eq!(percentile(&[], 50.0), None);
    }

    #[test]
    fn rank_correlation_by_hand() {
        // Monotone but not linear: Spearman 1, and -1 reversed.
        let a = [1.0, 2.0, 3.0, 4.0];
        let b = [1.0, 8.0, 27.0, 64.0];
        assert!((spearman(&a, &b).unwrap_or(0.0) - 1.0).abs() < 1e-12);
        let reversed = [64.0, 27.0, 8.0, 1.0];
        assert!((spearman(&a, &reversed).unwrap_or(0.0) + 1.0).abs() < 1e-12);
        // Ties share ranks: ranks of [1, 2, 2, 3] are [1, 2.5, 2.5, 4].
        assert_eq!(ranks(&[1.0, 2.0, 2.0, 3.0]), vec![1.0, 2.5, 2.5, 4.0]);
        // d = (0, 1, -1): 1 - 6 * 2 / (3 * 8) = 0.5.
        let rho = spearman(&[1.0, 2.0, 3.0], &[1.0, 3.0, 2.0]).unwrap_or(0.0);
        assert!((rho - 0.5).abs() < 1e-12, "{rho}");
        assert_eq!(spearman(&[1.0, 1.0], &[1.0, 2.0]), None);
    }
}
