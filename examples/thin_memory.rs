//! peak memory and time of one fast solve (run under `/usr/bin/time -f %M`):
//! `cargo run --release --example thin_memory -- normal|tangential A_OVER_H [GAMMA]`.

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
        nodes_per_panel: std::env::var("THIN_M").ok().and_then(|v| v.parse().ok()).unwrap_or(FastOptions::default().nodes_per_panel),
        ..FastOptions::default()
    };
    match args.get(1).map(String::as_str) {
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
            let t = WideTransform::new(&BodyKernel::new(&body, Response::Normal), 2.0 * lam).unwrap();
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
