//! The data of the rudder-table figure: Table 3's points and both readings of the
//! table between them (straight lines and the shape-preserving cubic), 0..90 deg.

use crate::model::rudder::TableReading;
use crate::model::ship::Ship;

use super::ANGLE_STEP_DEG;

/// Step of the readings' grid: finer than Figs. 9-10's, so that the cubic's bend at
/// the stall shows.
pub const READING_STEP_DEG: f64 = 0.25 * ANGLE_STEP_DEG;

/// (delta_e in degrees, C_LR0, C_DR0).
pub type TablePoint = [f64; 3];

/// The table's own points and each reading sampled over 0..90 deg (the table's
/// points included, so that each curve visibly passes through them).
#[derive(Debug, Clone, PartialEq)]
pub struct RudderTableReadings {
    pub points: Vec<TablePoint>,
    pub linear: Vec<TablePoint>,
    pub pchip: Vec<TablePoint>,
    /// How the ship's file reads the table.
    pub ship_reading: TableReading,
}

/// Both readings of `ship`'s Table 3 at the same points.
pub fn rudder_table_readings(ship: &Ship) -> RudderTableReadings {
    let table = &ship.rudder.table;
    let points: Vec<TablePoint> = table
        .angles_rad()
        .iter()
        .zip(table.lift().iter().zip(table.drag()))
        .map(|(&angle, (&lift, &drag))| [angle.to_degrees(), lift, drag])
        .collect();
    let steps = (90.0 / READING_STEP_DEG).round() as usize;
    let mut grid: Vec<f64> = (0..=steps).map(|i| i as f64 * READING_STEP_DEG).collect();
    grid.extend(
        points
            .iter()
            .map(|p| p[0])
            .filter(|d| (0.0..=90.0).contains(d)),
    );
    grid.sort_by(f64::total_cmp);
    grid.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let sample = |reading: TableReading| {
        let read = table.with_reading(reading);
        grid.iter()
            .map(|&deg| {
                let (lift, drag) = read.coefficients(deg.to_radians());
                [deg, lift, drag]
            })
            .collect()
    };
    RudderTableReadings {
        linear: sample(TableReading::Linear),
        pchip: sample(TableReading::Pchip),
        points,
        ship_reading: table.reading(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tanker() -> Ship {
        match crate::ship::io::bundled_tanker() {
            Ok(file) => Ship::from_file(&file),
            Err(e) => panic!("{e}"),
        }
    }

    #[test]
    fn both_readings_pass_through_table_3() {
        let r = rudder_table_readings(&tanker());
        assert_eq!(r.points.len(), 6);
        assert_eq!(r.points[3], [45.0, 0.5789, 0.425]);
        assert_eq!(r.linear.len(), 361);
        for curve in [&r.linear, &r.pchip] {
            for p in &r.points {
                let on = curve.iter().find(|c| (c[0] - p[0]).abs() < 1e-9);
                let Some(on) = on else {
                    panic!("no sample at {} deg", p[0]);
                };
                assert!((on[1] - p[1]).abs() < 1e-12 && (on[2] - p[2]).abs() < 1e-12);
            }
        }
        // Between the points they differ: the cubic lifts more at 10 deg.
        let at = |c: &[TablePoint], deg: f64| c.iter().find(|p| p[0] == deg).map(|p| p[1]);
        let (Some(lin), Some(cub)) = (at(&r.linear, 10.0), at(&r.pchip, 10.0)) else {
            panic!("no sample at 10 deg");
        };
        assert!((lin - 0.2401 * 10.0 / 15.0).abs() < 1e-12);
        assert!(cub > lin);
    }
}
