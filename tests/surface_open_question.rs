//! the paper's open question, first numbers: for the materials of Tables 4-6 at a/H = 5 and
//! the paper's load ratios, the exact stick ratio and displacement beside the stiff (A) and
//! soft (B) approximations. Slow (about two minutes): `cargo test --release --test
//! surface_open_question -- --ignored --nocapture`.

mod surface_common;

use coated_contact::materials::CoatedHalfSpace;
use coated_contact::slip::{Approximation, LoadState, SlipProblem};
use coated_contact::surface::sphere::Request;
use coated_contact::Accuracy;
use surface_common::*;

#[test]
#[ignore]
fn exact_against_stiff_and_soft() {
    let cases = [
        ("Table 4", CoatedHalfSpace::rigid_substrate(0.3).unwrap()),
        ("Table 5", CoatedHalfSpace::new(0.33, 0.33, 0.28).unwrap()),
        ("Table 6", CoatedHalfSpace::new(2.0, 0.3, 0.28).unwrap()),
    ];
    for (label, m) in cases {
        let (problem, _) = paper_pair(&m, 5.0);
        let axisym = SlipProblem::new(m, 5.0, &Accuracy::default()).unwrap();
        for gamma in [0.2, 0.4, 0.6, 0.8] {
            // the paper's load ratio: that of B at this stick ratio
            let b = axisym.solve(gamma, Approximation::Soft).unwrap();
            let ratio = b.px_over_f_pz;
            let a = match axisym
                .stick_ratio_for_load(ratio, Approximation::Stiff)
                .unwrap()
            {
                LoadState::PartialSlip(s) => s,
                LoadState::GrossSliding => unreachable!(),
            };
            let lv = levels(
                &problem,
                &[63, 91, 127],
                &Request {
                    stick: false,
                    load_ratio: Some(ratio),
                },
                1e-8,
            );
            // normalised by the Nystrom radius a = 1 (the fitted radius is good to only 4e-3 at a/H = 5)
            let stick = refined(&lv, 1.0, |l| l.slip.unwrap().stick_ratio * l.contact_radius);
            let cells = lv.last().unwrap().slip.unwrap().stick_ratio_cells
                * lv.last().unwrap().contact_radius;
            let disp = refined(&lv, 1.0, |l| {
                l.slip.unwrap().delta_mu1_a_over_px / l.contact_radius
            });
            let aspect = lv.last().unwrap().slip.unwrap().stick_aspect;
            println!(
                "{label} P_x/(f P_z) = {ratio:.4}: stick ratio exact {:.4} +- {:.1e} (cells {cells:.4}, aspect {aspect:.4}), A {:.4}, B {:.4}; Delta mu1 a/P_x exact {:.5} +- {:.1e}, A {:.5}, B {:.5}",
                stick.value, stick.estimate, a.stick_ratio, b.stick_ratio, disp.value, disp.estimate, a.delta_mu1_a_over_px, b.delta_mu1_a_over_px
            );
        }
    }
}
