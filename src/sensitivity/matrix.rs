//! The matrix of elasticities of one sweep: swept coefficients by the maneuver's
//! characteristics, the rows with the largest effect first.

use super::elasticity;
use super::runs::{LeftOut, SweepRuns};
use crate::characteristics::Characteristic;
use crate::coefficients::Group;
use crate::condition::Condition;

/// One coefficient's elasticities, in the order of [`Matrix::characteristics`]; None
/// where a side was not computed.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixRow {
    pub key: String,
    pub symbol: String,
    pub group: Group,
    pub elasticities: Vec<Option<f64>>,
}

impl MatrixRow {
    /// The largest |elasticity| of the row; None if none was computed.
    pub fn largest(&self) -> Option<f64> {
        self.elasticities
            .iter()
            .flatten()
            .map(|e| e.abs())
            .reduce(f64::max)
    }
}

/// A characteristic with no elasticities, and why.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unusable {
    /// The unperturbed run does not reach it.
    NotReached,
    /// Its unperturbed value is 0: no relative change.
    Zero,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Matrix {
    pub ship_name: String,
    pub condition: Condition,
    pub percent: f64,
    /// The columns: the characteristics the unperturbed run reaches with a nonzero
    /// value.
    pub characteristics: Vec<Characteristic>,
    /// Their unperturbed values.
    pub base: Vec<f64>,
    /// Largest |elasticity| first; rows with nothing computed last.
    pub rows: Vec<MatrixRow>,
    /// The coefficients not swept.
    pub left_out: Vec<LeftOut>,
    /// The maneuver's characteristics with no column.
    pub unusable: Vec<(Characteristic, Unusable)>,
}

impl Matrix {
    /// The elasticity of `characteristic` to the coefficient `key`.
    pub fn get(&self, key: &str, characteristic: Characteristic) -> Option<f64> {
        let column = self
            .characteristics
            .iter()
            .position(|c| *c == characteristic)?;
        let row = self.rows.iter().find(|r| r.key == key)?;
        row.elasticities.get(column).copied().flatten()
    }
}

impl SweepRuns {
    /// Every coefficient's elasticity for every usable characteristic.
    pub fn matrix(&self) -> Matrix {
        let mut columns = Vec::new();
        let mut unusable = Vec::new();
        for (index, (characteristic, base)) in
            self.characteristics.iter().zip(&self.base).enumerate()
        {
            match base {
                None => unusable.push((*characteristic, Unusable::NotReached)),
                Some(b) if *b == 0.0 => unusable.push((*characteristic, Unusable::Zero)),
                Some(b) => columns.push((index, *characteristic, *b)),
            }
        }
        let value = |outcome: &Result<Vec<Option<f64>>, _>, index: usize| match outcome {
            Ok(values) => values.get(index).copied().flatten(),
            Err(_) => None,
        };
        let mut rows: Vec<MatrixRow> = self
            .coefficients
            .iter()
            .map(|c| MatrixRow {
                key: c.key.clone(),
                symbol: c.symbol.clone(),
                group: c.group,
                elasticities: columns
                    .iter()
                    .map(|&(index, _, base)| {
                        let minus = value(&c.minus.outcome, index)?;
                        let plus = value(&c.plus.outcome, index)?;
                        Some(elasticity(base, minus, plus, self.percent))
                    })
                    .collect(),
            })
            .collect();
        rows.sort_by(|a, b| {
            let key = |row: &MatrixRow| row.largest().unwrap_or(f64::NEG_INFINITY);
            key(b).total_cmp(&key(a))
        });
        Matrix {
            ship_name: self.ship_name.clone(),
            condition: self.condition,
            percent: self.percent,
            characteristics: columns.iter().map(|&(_, c, _)| c).collect(),
            base: columns.iter().map(|&(_, _, b)| b).collect(),
            rows,
            left_out: self.left_out.clone(),
            unusable,
        }
    }
}
