//! Machine files: every preset and a fixture that uses every key of the schema load to
//! exactly the values recorded in `tests/data/machine_snapshot.txt` (recorded with the
//! hand-written `toml::Table` reader, before the typed `serde` reader replaced it).
//!
//! To record a new snapshot after an intended change of a preset:
//! `UPDATE_MACHINE_SNAPSHOT=1 cargo test --release --test machine_files`, and say why in the
//! commit.

use hydrogenerator::machine::{Machine, PRESETS};
use std::fmt::Write;

const SNAPSHOT: &str = "tests/data/machine_snapshot.txt";
const FIXTURE: &str = "tests/data/machine_all_features.toml";

/// Everything a machine resolves to, one item a line; floats in `{:?}`, which round-trips
/// exactly.
fn describe(m: &Machine) -> String {
    let mut s = String::new();
    writeln!(s, "name = {:?}", m.name).unwrap();
    writeln!(s, "model = {:?}", m.model).unwrap();
    writeln!(s, "description = {:?}", m.description).unwrap();
    for (k, v) in &m.values.0 {
        writeln!(s, "given {k} = {v:?}").unwrap();
    }
    for (k, v) in &m.effective_values().0 {
        writeln!(s, "effective {k} = {v:?}").unwrap();
    }
    for (k, v) in &m.assumptions {
        writeln!(s, "assumption {k} = {v:?}").unwrap();
    }
    writeln!(s, "shapes.rotor.upper = {:?}", m.shapes.rotor.upper).unwrap();
    writeln!(s, "shapes.rotor.lower = {:?}", m.shapes.rotor.lower).unwrap();
    writeln!(s, "shapes.stator.upper = {:?}", m.shapes.stator.upper).unwrap();
    writeln!(s, "shapes.stator.lower = {:?}", m.shapes.stator.lower).unwrap();
    // the weights of the shape cases are private: their effect, at a few angles
    for a in [0.0, 0.3, 1.7, 4.0] {
        for e in [
            hydrogenerator::magnetics::shapes::Edge::Upper,
            hydrogenerator::magnetics::shapes::Edge::Lower,
        ] {
            writeln!(
                s,
                "gap_reduction({a}, {e:?}) = {:?}",
                m.shapes.gap_reduction(a, a + 0.1, e)
            )
            .unwrap();
        }
    }
    for (i, c) in m.bearing_coefficients.iter().enumerate() {
        writeln!(s, "bearing_coefficients[{i}] = {c:?}").unwrap();
    }
    s
}

fn snapshot() -> String {
    let mut s = String::new();
    for (name, _) in PRESETS {
        writeln!(s, "== preset {name}").unwrap();
        s += &describe(&Machine::load(name, None).unwrap());
    }
    writeln!(s, "== file {FIXTURE}").unwrap();
    s += &describe(&Machine::load(FIXTURE, None).unwrap());
    s
}

#[test]
fn presets_and_fixture_load_to_the_recorded_values() {
    let now = snapshot();
    if std::env::var_os("UPDATE_MACHINE_SNAPSHOT").is_some() {
        std::fs::write(SNAPSHOT, &now).unwrap();
        return;
    }
    let before = std::fs::read_to_string(SNAPSHOT).expect("snapshot recorded (see the module doc)");
    for (i, (a, b)) in before.lines().zip(now.lines()).enumerate() {
        assert_eq!(a, b, "line {} of {SNAPSHOT} differs", i + 1);
    }
    assert_eq!(before.lines().count(), now.lines().count(), "number of lines");
}

// ---------------------------------------------------------------------------------------
// Messages: file, line, key and the nearest valid key

mod common;

use hydrogenerator::limits::{COEFFICIENT_FILE_MAX_BYTES, MACHINE_FILE_MAX_BYTES, MESSAGE_EXCERPT_CHARS};
use hydrogenerator::machine::MachineError;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// A fresh temporary folder for one test.
fn temp_dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hg_machine_files_{}_{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `f()`, which must answer within one second (a blocking read would hang the thread; the
/// test then fails instead of hanging).
fn within_a_second<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    let t0 = Instant::now();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    let r = rx
        .recv_timeout(Duration::from_secs(1))
        .unwrap_or_else(|_| panic!("{what}: no answer within 1 s"));
    assert!(t0.elapsed() < Duration::from_secs(1), "{what}: {:?}", t0.elapsed());
    r
}

fn load_err(path: &Path) -> String {
    let p = path.to_str().unwrap().to_string();
    within_a_second(&p.clone(), move || {
        Machine::load(&p, None).map(|_| ()).unwrap_err().to_string()
    })
}

#[test]
fn typical_mistakes_name_the_file_the_line_the_key_and_the_nearest_valid_key() {
    let dir = temp_dir("mistakes");
    let head = "name = \"t\"\nmodel = \"rigid4dof\"\n";
    for (body, line, want) in [
        (
            "[parameters]\nshaft.length = 4.7\nshaft.lenght = 3.0\n",
            5,
            "key 'shaft.lenght': unknown parameter of model 'rigid4dof'; did you mean 'shaft.length'?",
        ),
        (
            "[parameters.bearing]\nupper.clerance = 1e-4\n",
            4,
            "key 'bearing.upper.clerance': unknown parameter of model 'rigid4dof'; did you mean 'bearing.upper.clearance'?",
        ),
        ("descripton = \"x\"\n", 3, "key 'descripton': unknown key (valid here: name, model, description, parameters, assumptions, shapes, bearing); did you mean 'description'?"),
        ("\n\n[shapes.rotor.uper]\nvalues = [1e-5]\n", 5, "key 'shapes.rotor.uper': unknown key (valid here: upper, lower); did you mean 'shapes.rotor.upper'?"),
        ("[shapes.stator.lower]\nharmonic = [[1, 0, 0]]\n", 4, "did you mean 'shapes.stator.lower.harmonics'?"),
        (
            "[bearing.lower.coefficents]\nsource = \"s\"\n",
            3,
            "key 'bearing.lower.coefficents': unknown key (valid here: coefficients); bearing parameters go into [parameters]",
        ),
        (
            "[bearing.upper.coefficients]\nsource = \"s\"\nspeed = 1.0\nrow = []\n",
            6,
            "did you mean 'bearing.upper.coefficients.rows'?",
        ),
        ("[parameters]\nmagnetic.model = \"maxwel\"\n", 4, "expected one of linear, maxwell (or the number); did you mean 'maxwell'?"),
        (
            "[parameters]\nshaft.length = 400.0\n",
            4,
            "key 'shaft.length': parameter 'shaft.length' = 400 is outside its range [0.001, 100]",
        ),
        ("[parameters]\npole.count = 40.5\n", 4, "must be an integer"),
        ("[parameters]\nshaft.length = \"4.7\"\n", 4, "must be a number, not a string"),
        ("[parameters]\nshaft.length = 2024-01-01\n", 4, "must be a number, not a date-time"),
        ("[parameters\nshaft.length = 4.7\n", 3, "line 3, column 12: unclosed table, expected `]` (at \"[parameters\")"),
        ("[shapes.rotor.upper]\nvalues = [1e-5, nan]\n", 4, "key 'shapes.rotor.upper.values'"),
        ("[shapes.rotor.upper]\nharmonics = [[1, 1e-5, 0], [2.5, 0, 0]]\n", 4, "key 'shapes.rotor.upper.harmonics[1]': harmonic order k = 2.5"),
    ] {
        let path = dir.join("m.toml");
        std::fs::write(&path, format!("{head}{body}")).unwrap();
        let e = load_err(&path);
        let at = format!("machine file {}, line {line}", path.display());
        assert!(e.starts_with(&at), "{body:?}:\n{e}\nshould start with {at}");
        assert!(e.contains(want), "{body:?}:\n{e}\nshould contain {want}");
    }
    let e = Machine::parse("model = \"rigid4d0f\"\n", "x.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("line 1, key 'model'") && e.contains("did you mean 'rigid4dof'?"),
        "{e}"
    );
    let e = Machine::parse("name = \"x\"\n", "x.toml").unwrap_err().to_string();
    assert!(e.contains("missing 'model'"), "{e}");
    // the removed table keeps its way forward
    let e = Machine::parse("model = \"flexible_rim\"\n[stator_shape]\nangle = [0.0]\n", "x.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("line 2, key 'stator_shape'") && e.contains("[shapes.stator.upper]"),
        "{e}"
    );
}

// ---------------------------------------------------------------------------------------
// Bounded reading: only regular files of bounded size, short excerpts

#[cfg(unix)]
fn mkfifo(path: &Path) {
    let c = std::ffi::CString::new(path.to_str().unwrap()).unwrap();
    // SAFETY: `c` is a valid NUL-terminated path for the duration of the call.
    let rc = unsafe { libc::mkfifo(c.as_ptr(), 0o600) };
    assert_eq!(rc, 0, "mkfifo {}", path.display());
}

/// A machine file whose upper bearing's coefficients are the text file `file`.
fn with_coefficient_file(dir: &Path, file: &str) -> PathBuf {
    let m = dir.join("with_table.toml");
    std::fs::write(
        &m,
        format!(
            "model = \"rigid4dof\"\n[bearing.upper.coefficients]\nsource = \"s\"\nspeed = 1.0\nfile = \"{file}\"\n"
        ),
    )
    .unwrap();
    m
}

#[cfg(unix)]
#[test]
fn a_fifo_is_refused_at_once_as_machine_file_and_as_coefficient_table() {
    let dir = temp_dir("fifo");
    let fifo = dir.join("pipe");
    mkfifo(&fifo);
    let e = load_err(&fifo);
    assert!(e.contains("not a regular file (a FIFO)"), "{e}");
    // relative to the machine file's folder
    let e = load_err(&with_coefficient_file(&dir, "pipe"));
    assert!(
        e.contains("line 5, key 'bearing.upper.coefficients.file'") && e.contains("not a regular file (a FIFO)"),
        "{e}"
    );
    // through the FMU: fmi2SetString(machine) answers with an error and the reason
    let path = fifo.to_str().unwrap().to_string();
    let (status, log) = within_a_second("fmi2SetString(machine = FIFO)", move || {
        let f = common::Fmu::new("fifo");
        let s = f.set_string("machine", &path);
        (s, f.log.last())
    });
    assert_eq!(status, hydrogenerator::fmi::fmi2::types::FMI2_ERROR);
    assert!(log.contains("FIFO"), "{log}");
}

#[cfg(unix)]
#[test]
fn a_device_is_refused_unread() {
    let e = load_err(Path::new("/dev/zero"));
    assert!(e.contains("/dev/zero: not a regular file (a character device)"), "{e}");
    let dir = temp_dir("device");
    let e = load_err(&with_coefficient_file(&dir, "/dev/zero"));
    assert!(
        e.contains("key 'bearing.upper.coefficients.file'") && e.contains("character device"),
        "{e}"
    );
    let e = load_err(&dir);
    assert!(e.contains("not a regular file (a directory)"), "{e}");
}

#[test]
fn a_huge_file_is_refused_before_it_is_read() {
    let dir = temp_dir("huge");
    // sparse: 2 GiB of size, no blocks written
    let big = dir.join("big.toml");
    std::fs::File::create(&big).unwrap().set_len(2 << 30).unwrap();
    let e = load_err(&big);
    assert!(
        e.contains(&format!(
            "{} bytes, larger than the limit of {MACHINE_FILE_MAX_BYTES} bytes",
            2u64 << 30
        )),
        "{e}"
    );
    let table = dir.join("table.txt");
    std::fs::File::create(&table)
        .unwrap()
        .set_len(COEFFICIENT_FILE_MAX_BYTES + 1)
        .unwrap();
    let e = load_err(&with_coefficient_file(&dir, "table.txt"));
    assert!(
        e.contains(&format!("larger than the limit of {COEFFICIENT_FILE_MAX_BYTES} bytes")),
        "{e}"
    );
    // not text
    std::fs::write(&big, b"model = \"rigid4dof\"\n\xff\xfe\n").unwrap();
    let e = load_err(&big);
    assert!(e.contains("not UTF-8 text (invalid byte at offset 20)"), "{e}");
}

#[test]
fn messages_quote_only_short_excerpts_of_long_lines() {
    let dir = temp_dir("long");
    let path = dir.join("long.toml");
    let long = "x".repeat(1_500_000);
    let limit = 300 + 2 * MESSAGE_EXCERPT_CHARS + path.display().to_string().len();
    for (text, want) in [
        // a syntax error in a 1.5 MB line (an unterminated string)
        (format!("model = \"rigid4dof\"\ndescription = \"{long}\n"), "line 2"),
        // a 1.5 MB label, key, string where a number belongs, …
        (
            format!("model = \"rigid4dof\"\n[parameters]\nmagnetic.model = \"{long}\"\n"),
            "key 'magnetic.model'",
        ),
        (
            format!("model = \"rigid4dof\"\n[parameters]\n{long} = 1\n"),
            "unknown parameter",
        ),
        (
            format!("model = \"rigid4dof\"\n[parameters]\nshaft.length = \"{long}\"\n"),
            "must be a number",
        ),
        (
            format!("model = \"rigid4dof\"\n[assumptions]\nx = [\"{long}\"]\n"),
            "line 3",
        ),
        (format!("model = \"{long}\"\n"), "unknown model"),
        (
            format!("model = \"rigid4dof\"\n[shapes.rotor.upper]\nvalues = [1, 2, \"{long}\"]\n"),
            "line 3",
        ),
    ] {
        std::fs::write(&path, &text).unwrap();
        let e = load_err(&path);
        assert!(e.contains(want), "{}", &e[..e.len().min(500)]);
        assert!(e.len() < limit, "{} bytes: {}", e.len(), &e[..e.len().min(500)]);
    }
    // a 16 MB line is refused by size, unread
    std::fs::write(&path, format!("description = \"{}\"\n", "x".repeat(16 << 20))).unwrap();
    let e = load_err(&path);
    assert!(e.contains("larger than the limit") && e.len() < limit, "{e}");
    // a long unknown machine name is clipped too
    let e = Machine::load(&"y".repeat(1_000_000), None).unwrap_err();
    assert!(
        matches!(e, MachineError::NotFound(..)) && e.to_string().len() < limit,
        "{e}"
    );
}

// ---------------------------------------------------------------------------------------
// Paths: relative to the machine file, absolute, and the FMU's resources

#[test]
fn coefficient_files_relative_to_the_machine_file_or_absolute() {
    let dir = temp_dir("paths");
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    let src = Path::new("tests/data/machine_all_features_upper.txt");
    std::fs::copy(src, dir.join("sub/table.txt")).unwrap();
    let want = Machine::load(FIXTURE, None).unwrap().bearing_coefficients[0]
        .as_ref()
        .unwrap()
        .curves
        .clone();
    let fixture = std::fs::read_to_string(FIXTURE).unwrap();
    for (machine_at, file) in [
        ("sub/m.toml", "table.txt".to_string()),
        ("m.toml", "sub/table.txt".to_string()),
        ("other/m.toml", dir.join("sub/table.txt").to_str().unwrap().to_string()),
    ] {
        let m = dir.join(machine_at);
        std::fs::create_dir_all(m.parent().unwrap()).unwrap();
        std::fs::write(&m, fixture.replace("machine_all_features_upper.txt", &file)).unwrap();
        let got = Machine::load(m.to_str().unwrap(), None).unwrap();
        assert_eq!(
            got.bearing_coefficients[0].as_ref().unwrap().curves,
            want,
            "{machine_at}: {file}"
        );
    }
    // the FMU's resources folder: a relative machine path resolves there when it does not
    // exist relative to the working directory
    let m = Machine::load("sub/m.toml", Some(&dir)).unwrap();
    assert_eq!(m.bearing_coefficients[0].as_ref().unwrap().curves, want);
    assert!(matches!(
        Machine::load("sub/m.toml", None),
        Err(MachineError::NotFound(..))
    ));
}
