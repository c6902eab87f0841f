//! `docs/robot-protocol.md` against `swarm-wire`: every message table in the document is
//! generated from the types' own layout (offsets from `offset_of!`), every message and
//! field of the wire is in the document, and the document names nothing the wire lacks.

use swarm_wire::messages::layouts;

fn document() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/robot-protocol.md"
    ))
    .expect("docs/robot-protocol.md exists")
}

#[test]
fn every_message_table_of_the_protocol_document_matches_the_wire_types() {
    let doc = document();
    let mut missing = Vec::new();
    for m in layouts() {
        if !doc.contains(&m.markdown()) {
            missing.push(m.markdown());
        }
    }
    assert!(
        missing.is_empty(),
        "docs/robot-protocol.md lacks (or has other) tables; the wire says:\n\n{}",
        missing.join("\n")
    );
}

#[test]
fn the_protocol_document_names_no_type_or_field_the_wire_lacks() {
    let doc = document();
    let version = format!("swarm::v{}::", swarm_wire::PROTOCOL_VERSION);
    assert!(doc.contains(&format!(
        "protocol version **{}**",
        swarm_wire::PROTOCOL_VERSION
    )));
    let known: Vec<&str> = layouts().iter().map(|m| m.type_name).collect();
    for (at, _) in doc.match_indices("swarm::v") {
        let name: String = doc[at..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == ':' || *c == '_')
            .collect();
        assert!(
            name.starts_with(&version),
            "{name}: another protocol version"
        );
        if name == version {
            continue;
        }
        assert!(
            known.contains(&name.as_str()),
            "{name} is no message of swarm-wire"
        );
    }
    // Every field row of every table is a field of its message (the tables are whole).
    let fields: usize = layouts().iter().map(|m| m.fields.len()).sum();
    let rows = doc
        .lines()
        .filter(|l| l.starts_with("| `") && l.matches('|').count() == 5)
        .count();
    assert_eq!(
        rows, fields,
        "field rows in the document against fields in the wire"
    );
}

#[test]
fn the_protocol_document_names_every_service_and_variable_a_robot_uses() {
    let doc = document();
    for name in [
        swarm_wire::services::collision("<run>", 0).replace("/0/", "/<i>/"),
        swarm_wire::services::robot_wake("<run>", 0).replace("/0/", "/<i>/"),
        swarm_wire::services::estimate("<run>", 0).replace("/0/", "/<i>/"),
        swarm_wire::services::shard_wake("<run>", 0).replace("/0/", "/<k>/"),
    ] {
        assert!(doc.contains(&name), "the document lacks service {name}");
    }
    use swarm_wire::spec::env;
    for var in [
        env::RUN,
        env::ROBOT,
        env::SPEC,
        env::MODEL,
        env::IOX_ROOT,
        env::IOX_PREFIX,
        env::JOIN,
        env::PID,
    ] {
        assert!(doc.contains(var), "the document lacks {var}");
    }
}
