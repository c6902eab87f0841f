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
