//! peak memory and time of one fast solve (run under `/usr/bin/time -f %M`):
//! `cargo run --release --example thin_memory -- normal|tangential|stiff|soft A_OVER_H [GAMMA]`
//! (stiff, soft: micro-slip at c/a = 0.5 in that approximation).

use coated_contact::kernels::complex::{BodyKernel, Response};
use coated_contact::kernels::LayeredBody;
use coated_contact::thin::{
    solve_normal_fast, solve_tangential_fast, FastOptions, TangentialTransforms, WideTransform,
};
use coated_contact::CoatedHalfSpace;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let lam: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(1e3);
    let gamma: f64 = args.get(3).and_then(|a| a.parse().ok()).unwrap_or(0.0);
    let m = if gamma == 0.0 {
        CoatedHalfSpace::rigid_substrate(0.3).unwrap()
    } else {
        CoatedHalfSpace::new(gamma, 0.3, 0.28).unwrap()
    };
    let body = LayeredBody::new(&m);
    let clock = std::time::Instant::now();
    let o = FastOptions {
        nodes_per_panel: std::env::var("THIN_M")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(FastOptions::default().nodes_per_panel),
        ..FastOptions::default()
    };
    match args.get(1).map(String::as_str) {
        Some(ap @ ("stiff" | "soft")) => {
            let t = |r: Response| {
                std::sync::Arc::new(
                    WideTransform::new(&BodyKernel::new(&body, r), 2.0 * lam).unwrap(),
                )
            };
            let approximation = if ap == "stiff" {
                coated_contact::slip::Approximation::Stiff
            } else {
                coated_contact::slip::Approximation::Soft
            };
            let s = coated_contact::thin::solve_slip_fast(
                t(Response::Normal),
                t(Response::Longitudinal),
                t(Response::Transverse),
                m.nu1,
                lam,
                0.5,
                approximation,
                &o,
            )
            .unwrap();
            println!(
                "slip ({ap}) a/H {lam} Gamma {gamma} c/a 0.5: {:.3} s, P_x/(f P_z) {:.12}, Delta mu1 a/P_x {:.12e}, centre {:.12}, delta/f {:.3e}, est {:.1e}, {} nodes, {} GMRES",
                clock.elapsed().as_secs_f64(),
                s.px_over_f_pz,
                s.delta_mu1_a_over_px,
                s.center_symmetric_shear,
                s.delta_over_f,
                s.error_estimate,
                s.nodes,
                s.iterations
            );
        }
        Some("tangential") => {
            let fl = WideTransform::new(&BodyKernel::new(&body, Response::Longitudinal), 2.0 * lam)
                .unwrap();
            let ft = WideTransform::new(&BodyKernel::new(&body, Response::Transverse), 2.0 * lam)
                .unwrap();
            let tr = TangentialTransforms {
                longitudinal: &fl,
                transverse: &ft,
            };
            let s = solve_tangential_fast(&tr, m.nu1, lam, &o).unwrap();
            println!(
                "tangential a/H {lam} Gamma {gamma}: {:.3} s, compliance {:.12}, est {:.1e}, {} nodes, {} GMRES",
                clock.elapsed().as_secs_f64(),
                s.compliance,
                s.error_estimate,
                s.nodes,
                s.iterations
            );
        }
        _ => {
            let t =
                WideTransform::new(&BodyKernel::new(&body, Response::Normal), 2.0 * lam).unwrap();
            let s = solve_normal_fast(&t, lam, &o).unwrap();
            println!(
                "normal a/H {lam} Gamma {gamma}: {:.3} s, C1 {:.12} C2 {:.12e} C3 {:.12}, est {:.1e}, {} nodes, {} CG",
                clock.elapsed().as_secs_f64(),
                s.c1,
                s.c2,
                s.c3,
                s.error_estimate,
                s.nodes,
                s.iterations
            );
        }
    }
}
