//! The FMU's `documentation/index.html` rendered in headless Chromium (issue 11.7): the page
//! renders (a screenshot is written and the browser's DOM holds the tables), and every link of
//! the table of contents, and every other in-page link, resolves to an element of the rendered
//! DOM. The browser is Debian's `chromium-headless-shell` (`make browser` installs it); without
//! one the test fails when `HG_REQUIRE_BROWSER=1` (as `make test` sets) and is skipped with a
//! message otherwise.

use std::path::{Path, PathBuf};
use std::process::Command;

fn browser() -> Option<PathBuf> {
    let names = [
        "chromium-headless-shell",
        "chromium",
        "chromium-browser",
        "google-chrome",
    ];
    let path = std::env::var_os("PATH")?;
    for dir in std::env::split_paths(&path) {
        for n in names {
            let p = dir.join(n);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

fn chromium(b: &Path, args: &[&str], page: &Path) -> std::process::Output {
    Command::new(b)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run"])
        .arg(format!("--user-data-dir={}", page.with_extension("profile").display()))
        .args(args)
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("browser runs")
}

/// Attribute values `attr="…"` in `html`.
fn attrs<'a>(html: &'a str, attr: &str) -> Vec<&'a str> {
    let pat = format!(" {attr}=\"");
    html.split(pat.as_str())
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .collect()
}

fn check(model: &str, dir: &Path, b: &Path) {
    let page = dir.join(format!("{model}.html"));
    let st = Command::new(env!("CARGO_BIN_EXE_hydrogenerator"))
        .args(["documentation", "--model", model, "-o"])
        .arg(&page)
        .status()
        .unwrap();
    assert!(st.success(), "{model}: documentation command");

    // renders: a screenshot of the first screen
    let shot = dir.join(format!("{model}.png"));
    let o = chromium(
        b,
        &[&format!("--screenshot={}", shot.display()), "--window-size=1280,1600"],
        &page,
    );
    assert!(
        o.status.success(),
        "{model}: screenshot: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let png = std::fs::read(&shot).expect("screenshot written");
    assert!(
        png.starts_with(b"\x89PNG\r\n\x1a\n") && png.len() > 10_000,
        "{model}: screenshot is a PNG with content"
    );

    // the DOM the browser built: tables, a table of contents, every link resolving
    let o = chromium(b, &["--dump-dom"], &page);
    assert!(o.status.success(), "{model}: dump-dom");
    let dom = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(
        dom.contains("<nav id=\"contents\">"),
        "{model}: contents in the rendered DOM"
    );
    assert!(dom.matches("<table>").count() >= 3, "{model}: tables rendered");
    let ids = attrs(&dom, "id");
    let toc = dom
        .split("<nav id=\"contents\">")
        .nth(1)
        .unwrap()
        .split("</nav>")
        .next()
        .unwrap();
    let toc_links = attrs(toc, "href");
    assert!(toc_links.len() >= 5, "{model}: {} contents links", toc_links.len());
    let links = attrs(&dom, "href");
    for h in &links {
        let frag = h
            .strip_prefix('#')
            .unwrap_or_else(|| panic!("{model}: link {h} leaves the page"));
        assert!(
            ids.contains(&frag),
            "{model}: link {h} has no target in the rendered page"
        );
    }
    eprintln!(
        "{model}: rendered ({} bytes of DOM, screenshot {} bytes), {} contents links and {} links resolve",
        dom.len(),
        png.len(),
        toc_links.len(),
        links.len()
    );
}

#[test]
fn documentation_pages_render_and_their_links_resolve() {
    let Some(b) = browser() else {
        assert!(
            std::env::var("HG_REQUIRE_BROWSER").as_deref() != Ok("1"),
            "no headless Chromium on PATH (make browser installs chromium-headless-shell)"
        );
        eprintln!("SKIPPED: no headless Chromium on PATH (make browser installs chromium-headless-shell)");
        return;
    };
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("documentation_page");
    std::fs::create_dir_all(&dir).unwrap();
    for model in ["HydroGenerator", "HydroTurbine", "HydroGovernor", "PowerGrid"] {
        check(model, &dir, &b);
    }
}
