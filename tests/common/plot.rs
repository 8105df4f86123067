//! Figures drawn from the runs the tests check (the crate's `plot` module).
use origami_robot::plot::{render, save, Panel, Series, BLACK, BLUE, RED};
use std::path::Path;

type Fail = Box<dyn std::error::Error>;

/// The closed loop: the path of G with the waypoints (left), the SMA temperatures and the
/// heater currents against time (right), for each run (t, x_G, y_G, T_A, T_B, I_A, I_B).
/// The temperatures and currents are those of the first run.
pub fn closed_loop(
    path: &str,
    waypoints: &[(f64, f64)],
    runs: &[(&str, &[[f64; 7]])],
) -> Result<(), Fail> {
    let colors = [BLUE, RED];
    let column = |run: &[[f64; 7]], k: usize| run.iter().map(|r| r[k]).collect::<Vec<f64>>();
    let mut paths = Panel::new("Closed loop: path of G and waypoints", "x [m]", "y [m]");
    paths.equal = true;
    for ((name, run), color) in runs.iter().zip(colors) {
        paths = paths.with(Series::line(name, color, column(run, 1), column(run, 2)).width(2.0));
    }
    let (wx, wy) = waypoints.iter().copied().unzip();
    paths = paths.with(Series::points("waypoints", BLACK, wx, wy).width(5.0));

    let me = runs.first().map_or(&[][..], |r| r.1);
    let t = column(me, 0);
    let t_end = runs
        .iter()
        .flat_map(|(_, r)| r.iter().map(|r| r[0]))
        .fold(0.0, f64::max);
    let mut temps = Panel::new("SMA temperatures (Model Exchange run)", "t [s]", "T [K]")
        .with(Series::line("T_A (left)", BLUE, t.clone(), column(me, 3)))
        .with(Series::line("T_B (right)", RED, t.clone(), column(me, 4)));
    temps.xrange = Some((0.0, t_end));
    temps.yrange = Some((280.0, 370.0));
    let i_max = me.iter().map(|r| r[5].max(r[6])).fold(1.0, f64::max);
    let mut currents = Panel::new("Heater currents", "t [s]", "I [A]")
        .with(Series::line("I_A", BLUE, t.clone(), column(me, 5)))
        .with(Series::line("I_B", RED, t, column(me, 6)));
    currents.xrange = Some((0.0, t_end));
    currents.yrange = Some((0.0, 1.1 * i_max));

    let svg = render(
        "Closed loop on the square: robot, SMA heater and steering controller FMUs",
        &[paths, temps, currents],
        3,
        460.0,
        460.0,
    );
    save(Path::new(path), &svg)?;
    Ok(())
}
