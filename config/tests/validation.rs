//! Scenario validation: every shipped scenario loads, and bad fields are named.

use swarm_config::{Overrides, Scenario, ScenarioSource};

const RING: &str = include_str!("../scenarios/ring10.toml");

fn load_text(text: &str) -> Result<Scenario, swarm_config::ConfigError> {
    Scenario::from_toml(
        text,
        ScenarioSource::File("bad.toml".into()),
        Overrides::default(),
    )
}

#[test]
fn shipped_scenarios_load_with_areas_from_their_geometry() {
    let ring = Scenario::load("ring10", Overrides::default()).unwrap();
    assert_eq!(ring.model.cells(), 10);
    assert_eq!(ring.model.robots, 45);
    assert_eq!(ring.ticks, 300);
    assert!((ring.model.areas[0] - 0.20 * 0.2).abs() < 1e-15);
    assert!((ring.model.transition[0][0] - 0.07 / 0.20).abs() < 1e-15);
    assert!((ring.model.transition[1][0] - (1.0 - 0.07 / 0.20)).abs() < 1e-15);
    // Stationary: mu_bar = P mu_bar.
    let p = ring.model.transition_matrix();
    let mu = ring.model.initial_vector();
    assert!((p * &mu - &mu).amax() < 1e-12);

    let stat = Scenario::load("static10", Overrides::default()).unwrap();
    assert_eq!(stat.ticks, 1500);
    assert_eq!(stat.model.initial, vec![0.1; 10]);
    assert_eq!(stat.model.transition[3][3], 1.0);
}

#[test]
fn overrides_replace_robots_and_ticks() {
    let s = Scenario::load(
        "ring10",
        Overrides {
            robots: Some(7),
            ticks: Some(9),
            ..Overrides::default()
        },
    )
    .unwrap();
    assert_eq!((s.model.robots, s.ticks), (7, 9));
}

fn field_of(text: &str) -> String {
    let e = load_text(text).expect_err("must be rejected");
    assert!(e.to_string().contains("bad.toml"), "{e}");
    e.field
}

#[test]
fn errors_name_the_field_at_fault() {
    assert_eq!(
        field_of(&RING.replace("robots = 45", "robots = 0")),
        "robots"
    );
    assert_eq!(
        field_of(&RING.replace("radius = 0.03", "radius = -0.03")),
        "radius"
    );
    assert_eq!(
        field_of(&RING.replace("robots = 45", "robots = 45\nspeed = 3")),
        "speed"
    );
    assert_eq!(field_of(&RING.replace("ticks = 300\n", "")), "ticks");
    assert_eq!(
        field_of(&RING.replace("0.20, 0.17", "0.0, 0.17")),
        "geometry.widths[0]"
    );
    assert_eq!(
        field_of(&RING.replace("epsilon = 0.07", "epsilon = 0.5")),
        "motion.transition"
    );
    assert_eq!(
        field_of(&RING.replace("robots = 45", "robots = 100000")),
        "robots"
    );
    let matrix = RING.replace(
        "transition = { ring-congestion = { epsilon = 0.07 } }",
        "transition = { matrix = [[0.5, 0.5], [0.5, 0.5]] }",
    );
    assert_eq!(field_of(&matrix), "motion.transition");
}

#[test]
fn a_toml_syntax_error_reports_its_line() {
    let e = load_text(&RING.replace("ticks = 300", "ticks = = 300")).unwrap_err();
    assert_eq!(
        e.line,
        Some(RING.lines().position(|l| l.starts_with("ticks")).unwrap() + 1)
    );
}

#[test]
fn unknown_scenario_names_list_the_builtin_ones() {
    let e = Scenario::load("nope", Overrides::default()).unwrap_err();
    assert!(e.problem.contains("ring10"), "{e}");
}

#[test]
fn loop_track_cells_split_corners_on_the_diagonal_and_areas_add_up() {
    let s = Scenario::load_uncalibrated("track4", Overrides::default()).unwrap();
    let swarm_config::Geometry::LoopTrack(track) = s.geometry else {
        panic!("track4 is a loop track")
    };
    // widths [bottom 0.15, right 0.5, top 0.35, left 0.7] in a 3.2 x 2 arena.
    assert_eq!(track.cell_of(1.5, 0.05), 0);
    assert_eq!(track.cell_of(3.0, 1.0), 1);
    assert_eq!(track.cell_of(1.5, 1.9), 2);
    assert_eq!(track.cell_of(0.3, 1.0), 3);
    // Bottom-right corner (x > 2.7, y < 0.15): near the bottom wall it is bottom, near the
    // right wall it is right.
    assert_eq!(track.cell_of(2.75, 0.01), 0);
    assert_eq!(track.cell_of(3.15, 0.14), 1);
    // Top-left corner (x < 0.7, y > 1.65).
    assert_eq!(track.cell_of(0.65, 1.95), 2);
    assert_eq!(track.cell_of(0.05, 1.7), 3);
    let free = 3.2 * 2.0 - (3.2 - 0.7 - 0.5) * (2.0 - 0.15 - 0.35);
    let total: f64 = s.model.areas.iter().sum();
    assert!(
        (total - free).abs() < 1e-12,
        "areas sum {total}, free space {free}"
    );
}

#[test]
fn sensor_noise_and_estimator_fields_load_and_robots_can_be_told_nothing() {
    let text = RING.replace("seed = 1\n", "seed = 1\nestimator = \"fixed-lag:3\"\n")
        + "\n[sensor]\nmiss = 0.1\nfalse_alarm = 0.05\n";
    let s = load_text(&text).unwrap();
    assert_eq!(s.estimator, swarm_config::Estimator::FixedLag(3));
    assert_eq!((s.sensor.miss, s.sensor.false_alarm), (0.1, 0.05));
    assert_eq!(
        s.model.sensor, s.sensor,
        "robots are told the noise by default"
    );

    let untold = load_text(&text.replace(
        "false_alarm = 0.05\n",
        "false_alarm = 0.05\nrobots_know = false\n",
    ))
    .unwrap();
    assert_eq!(untold.sensor, s.sensor);
    assert!(untold.model.sensor.is_perfect());

    let overridden = Scenario::from_toml(
        &text,
        ScenarioSource::File("bad.toml".into()),
        Overrides {
            estimator: Some(swarm_config::Estimator::CountAware),
            miss: Some(0.0),
            noise_unaware: true,
            ..Overrides::default()
        },
    )
    .unwrap();
    assert_eq!(overridden.estimator, swarm_config::Estimator::CountAware);
    assert_eq!(overridden.sensor.miss, 0.0);
    assert!(overridden.model.sensor.is_perfect());
}

#[test]
fn the_corrected_mean_field_is_an_emission_of_markov_scenarios_only() {
    let text = RING.replace(
        "initial = \"stationary\"",
        "initial = \"stationary\"\nemission = \"mean-field-corrected\"",
    );
    let s = load_text(&text).unwrap();
    assert!(matches!(
        s.model.emission,
        swarm_config::Emission::MeanFieldCorrected { .. }
    ));
    assert_eq!(
        field_of(&RING.replace(
            "initial = \"stationary\"",
            "initial = \"stationary\"\nemission = \"calibrated\""
        )),
        "motion.emission"
    );
}

#[test]
fn keep_density_deepens_rectangle_cells_so_the_collision_model_stays_the_scenarios() {
    let ring = Scenario::load("ring10", Overrides::default()).unwrap();
    let big = Scenario::load(
        "ring10",
        Overrides {
            robots: Some(4500),
            keep_density: true,
            ..Overrides::default()
        },
    )
    .unwrap();
    assert_eq!(big.model.robots, 4500);
    for (a, b) in ring.model.areas.iter().zip(&big.model.areas) {
        assert!((b / a - 100.0).abs() < 1e-9, "{a} -> {b}");
    }
    let mu = ring.model.initial_vector();
    let (phi, big_phi) = (
        ring.model.collision_probability(&mu),
        big.model.collision_probability(&mu),
    );
    assert!(
        (phi - big_phi).amax() < 1e-12,
        "the same density, the same phi"
    );
    // Without it, the swarm does not fit, and the message says what to do.
    let e = Scenario::load(
        "ring10",
        Overrides {
            robots: Some(4500),
            ..Overrides::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("--keep-density"), "{e}");
}
