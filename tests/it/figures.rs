//! The report's figures over every shipped case: a scene in plan view in
//! each report, no legend over data (checked on the layout, not by eye),
//! axes that end at the data, and alt text for every figure.

use ejreport::analysis::analyse;
use ejreport::chart::{LegendPlacement, legend_placement};
use ejreport::report::figures;

use crate::common::{case, shipped_cases};

#[test]
fn every_shipped_case_has_a_scene_and_no_legend_over_data() {
    for path in shipped_cases() {
        let analysis = analyse(&case(&path));
        let all = figures::all(&analysis);
        let name = path.display();
        assert!(
            all.iter().any(|f| f.file == "figures/scene.svg"),
            "{name}: no scene"
        );
        for figure in &all {
            match legend_placement(&figure.chart).unwrap() {
                Some(LegendPlacement::Inside { covered }) => {
                    assert_eq!(covered, 0, "{name}: {} legend covers data", figure.file)
                }
                Some(LegendPlacement::Outside) | None => {}
            }
            assert!(
                figure.alt.len() > 40 && figure.alt.ends_with('.'),
                "{name}: {} alt text {:?}",
                figure.file,
                figure.alt
            );
            ejreport::chart::render_svg(&figure.chart).unwrap();
        }
    }
}

#[test]
fn rest_figures_end_at_the_total_roll() {
    for path in shipped_cases() {
        let analysis = analyse(&case(&path));
        for (o, figure) in analysis.occupants.iter().zip(
            figures::all(&analysis)
                .into_iter()
                .filter(|f| f.file.ends_with("-rest.svg")),
        ) {
            let total = o
                .solutions
                .iter()
                .map(|s| s.model.motion.total_roll())
                .fold(0.0, f64::max)
                / std::f64::consts::TAU;
            assert_eq!(
                figure.chart.x_range,
                Some((0.0, total)),
                "{}",
                path.display()
            );
        }
    }
}

#[test]
fn alt_text_describes_the_data() {
    let analysis = analyse(&case(&crate::common::repo("cases/expedition-dolly.yaml")));
    let all = figures::all(&analysis);
    let alt = |file: &str| {
        all.iter()
            .find(|f| f.file == file)
            .unwrap_or_else(|| panic!("{file}"))
            .alt
            .clone()
    };
    // 1L: the documented 191 ft, crossed in scenario R2+ at rolls 0.64 to
    // 0.77 (the paper's Table 3 range for 1L is 0.64 to 0.75 in its
    // low-drag corners; ejreport's scenario table gives the same span).
    let rest = alt("figures/01-1L-rest.svg");
    assert!(
        rest.starts_with("Predicted rest position against roll number at ejection for 8 corners; the documented 191 ft is crossed by scenario R2+ at rolls 0.64 to 0.77"),
        "{rest}"
    );
    let scene = alt("figures/scene.svg");
    assert!(scene.contains("runs straight along x from the origin to the vehicle's rest at (106.0 ft, 0.0 ft), 4.00 rolls later"), "{scene}");
    assert!(
        scene.contains("occupant 1L documented at rest at (191.0 ft, 0.0 ft)"),
        "{scene}"
    );
    let speed = alt("figures/vehicle-speed.svg");
    assert!(
        speed.contains("f_d = 0.30: 30.9 mph at roll 0.00"),
        "{speed}"
    );
    // Every image of the report carries its figure's alt text.
    let text = std::fs::read_to_string(crate::common::repo("cases/expedition-dolly.yaml")).unwrap();
    let rendered =
        ejreport::report::render(&analysis, "expedition-dolly.yaml", &text, None).unwrap();
    let images = rendered.typst.matches("image(").count();
    assert_eq!(images, all.len());
    assert_eq!(rendered.typst.matches(", alt: \"").count(), images);
}
