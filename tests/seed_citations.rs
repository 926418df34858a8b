//! The report's citations against the thesis itself: every passage it cites holds what the
//! report quotes from it, on the lines it names, and every "seed N" in docs/reproduction.md is
//! one of those passages. Reads ../shared/seed/ (the thesis as text); where that folder is not
//! beside the project the test says so and checks nothing.
#[path = "../src/report.rs"]
#[allow(dead_code)]
mod report;

use std::path::Path;

/// The thesis's lines (1-based: `lines[n - 1]` is line n), if the seed is here.
fn seed_lines() -> Option<Vec<String>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/seed");
    let file = std::fs::read_dir(&dir)
        .ok()?
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .find(|p| p.extension().is_some_and(|x| x == "txt"))?;
    Some(
        std::fs::read_to_string(file)
            .ok()?
            .lines()
            .map(str::to_string)
            .collect(),
    )
}

#[test]
fn every_cited_passage_holds_what_the_report_quotes() {
    let Some(lines) = seed_lines() else {
        eprintln!(
            "SKIPPED: ../shared/seed/ is not beside the project; the citations are not checked"
        );
        return;
    };
    for c in report::CITES {
        let text = lines[c.first - 1..c.last].join("\n");
        for q in c.quotes {
            assert!(text.contains(q), "{}: '{q}' is not on those lines", c.at());
        }
    }
}

#[test]
fn every_seed_line_the_report_names_is_a_checked_passage() {
    if seed_lines().is_none() {
        eprintln!("SKIPPED: ../shared/seed/ is not beside the project");
        return;
    }
    let md =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/reproduction.md"))
            .unwrap();
    let covered = |n: usize| {
        report::CITES
            .iter()
            .any(|c| (c.first..=c.last).contains(&n))
    };
    let mut named = 0;
    // "seed 1905", "seed 1571-1575", "seed 2351, 2432"
    for (i, _) in md.match_indices("seed ") {
        let rest = &md[i + 5..];
        let list: String = rest
            .chars()
            .take_while(|ch| ch.is_ascii_digit() || matches!(ch, '-' | ',' | ' '))
            .collect();
        for part in list.split(',') {
            let nums: Vec<usize> = part
                .split('-')
                .filter_map(|x| x.trim().parse().ok())
                .collect();
            for n in nums {
                named += 1;
                assert!(
                    covered(n),
                    "docs/reproduction.md names seed line {n}, which no Cite checks"
                );
            }
        }
    }
    assert!(named >= 10, "{named} seed lines named");
}
