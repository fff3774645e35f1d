//! `curvdem eval` for the special-function and Hertz–Mindlin kernels, through the binary.

mod common;

fn eval(kernel: &str, method: &str, input: &str) -> (i32, String, String) { common::curvdem_with_input(&["eval", kernel, "--method", method], input) }

fn last_row(out: &str) -> Vec<String> {
    out.lines().last().unwrap().split(',').map(String::from).collect()
}

#[test]
fn elliptic_appends_k_e_d1_d2_and_passes_extra_columns() {
    let (code, out, err) = eval("elliptic", "accurate", "id,m\nzero,0\nhalf,0.5\n");
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().next().unwrap(), "id,m,K,E,D1,D2");
    let r = last_row(&out);
    assert_eq!(r[0], "half");
    // K(1/2) = 1.854074677301372 (A&S Table 17.1)
    let k: f64 = r[2].parse().unwrap();
    assert!((k - 1.854_074_677_301_372).abs() < 1e-14);
    let first: Vec<&str> = out.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(first[4], "7.8539816339744828e-1"); // D1(0) = π/4, 17 digits
}

#[test]
fn ellipse_ratio_paper_and_accurate() {
    for method in ["accurate", "paper"] {
        let (code, out, err) = eval("ellipse-ratio", method, "beta\n1\n100\n");
        assert_eq!(code, 0, "{err}");
        let a: f64 = last_row(&out)[1].parse().unwrap();
        assert!((a - 0.054984018).abs() < 1e-5, "{method}: {a}");
    }
}

#[test]
fn hm_and_hm_sphere_agree_for_spheres() {
    let (c1, o1, e1) = eval("hm", "accurate", "rho1_i,rho2_i,rho1_j,rho2_j,omega,delta,G_i,nu_i,G_j,nu_j\n2000,2000,2000,2000,0,1e-6,29e9,0.31,29e9,0.31\n");
    let (c2, o2, e2) = eval("hm-sphere", "accurate", "R_i,R_j,delta,G_i,nu_i,G_j,nu_j\n5e-4,5e-4,1e-6,29e9,0.31,29e9,0.31\n");
    assert_eq!((c1, c2), (0, 0), "{e1} {e2}");
    assert_eq!(o1.lines().next().unwrap().split(',').skip(10).collect::<Vec<_>>(), ["alpha", "a", "b", "Fn", "Kn", "kn", "kx", "ky", "ks"]);
    let h: Vec<f64> = last_row(&o1)[10..].iter().map(|s| s.parse().unwrap()).collect();
    let s: Vec<f64> = last_row(&o2)[7..].iter().map(|s| s.parse().unwrap()).collect();
    for (x, y) in [(h[3], s[0]), (h[4], s[1]), (h[5], s[2]), (h[8], s[3])] {
        assert!(((x - y) / y).abs() < 1e-12, "{x} vs {y}");
    }
}

#[test]
fn bad_row_names_row_and_column_and_fails() {
    let (code, _, err) = eval("ellipse-ratio", "accurate", "beta\n2\n0.5\n");
    assert_ne!(code, 0);
    assert!(err.contains("row 2") && err.contains("beta"), "{err}");
    let (code, _, err) = eval("hm", "paper", "rho1_i,rho2_i,rho1_j,rho2_j,omega,delta,G_i,nu_i,G_j,nu_j\n1,1,1,1,0,1e-6,29e9,0.31,29e9,0.7\n");
    assert_ne!(code, 0);
    assert!(err.contains("row 1") && err.contains("nu_j"), "{err}");
    let (code, _, err) = eval("elliptic", "accurate", "m\nx\n");
    assert_ne!(code, 0);
    assert!(err.contains("row 1") && err.contains("`m`"), "{err}");
}
