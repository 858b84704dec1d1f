//! Export options: defaults, both JSON spellings, and a clear error naming each bad option.

use eigengait_core::export::{ExportOptions, Format, Keep, Units};
use eigengait_core::Error;

fn param_error(json: &str) -> String {
    match ExportOptions::from_json(json) {
        Err(e @ Error::Param { .. }) => e.to_string(),
        other => panic!("{json}: expected a parameter error, got {other:?}"),
    }
}

#[test]
fn an_empty_object_gives_the_defaults() {
    let o = ExportOptions::from_json("{}").unwrap();
    assert_eq!(o, ExportOptions::default());
    assert_eq!((o.fps, o.cycles, o.units, o.format), (30, 1, Units::M, Format::Bvh));
    assert!(!o.in_place && !o.straight && !o.foot_lock && !o.tpose);
    assert_eq!(o.keep, Keep::Stride);
}

#[test]
fn camel_case_and_snake_case_names_are_both_read() {
    let camel = r#"{"fps":60,"keep":"speed","cycles":4,"units":"cm","inPlace":true,"straight":true,"footLock":true,"tpose":true,"format":"bvh"}"#;
    let snake = r#"{"fps":60,"keep":"speed","cycles":4,"units":"cm","in_place":true,"straight":true,"foot_lock":true,"tpose":true,"format":"bvh"}"#;
    let a = ExportOptions::from_json(camel).unwrap();
    assert_eq!(a, ExportOptions::from_json(snake).unwrap());
    assert_eq!((a.fps, a.cycles, a.units, a.format), (60, 4, Units::Cm, Format::Bvh));
    assert!(a.in_place && a.straight && a.foot_lock && a.tpose);
    assert_eq!(a.keep, Keep::Speed);
    // The manifest writes camelCase, and that reads back.
    let written = serde_json::to_string(&a).unwrap();
    assert!(
        written.contains("\"inPlace\":true")
            && written.contains("\"footLock\":true")
            && written.contains("\"keep\":\"speed\""),
        "{written}"
    );
    assert_eq!(ExportOptions::from_json(&written).unwrap(), a);
}

#[test]
fn bad_options_name_the_option_and_its_range() {
    for (json, needle) in [
        (r#"{"fps":0}"#, "fps: must be a whole number of frames per second in 1..=240 (got 0)"),
        (r#"{"fps":241}"#, "fps: must be a whole number of frames per second in 1..=240 (got 241)"),
        (
            r#"{"fps":29.97}"#,
            "fps: must be a whole number of frames per second in 1..=240 (got 29.97)",
        ),
        (r#"{"fps":-30}"#, "(got -30)"),
        (r#"{"cycles":0}"#, "cycles: must be a whole number of cycles in 1..=100 (got 0)"),
        (r#"{"cycles":101}"#, "cycles: must be a whole number of cycles in 1..=100 (got 101)"),
        (r#"{"cycles":1.5}"#, "cycles: must be a whole number of cycles in 1..=100 (got 1.5)"),
        (r#"{"units":"mm"}"#, "units: must be \"m\" or \"cm\" (got \"mm\")"),
        (r#"{"keep":"time"}"#, "keep: must be \"stride\" or \"speed\" (got \"time\")"),
        (r#"{"format":"fbx"}"#, "format: must be \"bvh\" or \"glb\" (got \"fbx\")"),
        (r#"{"speed":2}"#, "unknown field `speed`"),
        (r#"{"fps":"30"}"#, "not valid options JSON"),
    ] {
        let m = param_error(json);
        assert!(m.contains(needle), "{json}: {m}");
    }
}

#[test]
fn a_struct_built_in_code_is_checked_too() {
    let o = ExportOptions { fps: 500, ..ExportOptions::default() };
    assert!(o.validate().unwrap_err().to_string().contains("parameter fps"));
    let o = ExportOptions { cycles: 0, ..ExportOptions::default() };
    assert!(o.validate().unwrap_err().to_string().contains("parameter cycles"));
}
