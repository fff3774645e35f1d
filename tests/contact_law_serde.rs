//! The contact law in checkpoints and summaries: laws written before the elliptical kernel's
//! method was part of the law read back as the accurate method; a chosen method round-trips.

use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::Method;

#[test]
fn a_hertz_mindlin_law_without_a_method_reads_as_accurate() {
    // the form of every checkpoint written before the method was part of the law
    let old = r#"{"HertzMindlin":{"shear_modulus":29000000000.0,"poisson":0.31}}"#;
    let law: ContactLaw = serde_json::from_str(old).unwrap();
    assert_eq!(law, ContactLaw::HM_QUARTZ);
    let ls: ContactLaw = serde_json::from_str(r#"{"LinearSpring":{"kn":300000.0,"ks":300000.0}}"#).unwrap();
    assert_eq!(ls, ContactLaw::LS1);
}

#[test]
fn the_method_round_trips() {
    let law = ContactLaw::HM_QUARTZ.with_method(Method::Paper);
    let text = serde_json::to_string(&law).unwrap();
    assert!(text.contains("\"method\":\"Paper\""), "{text}");
    assert_eq!(serde_json::from_str::<ContactLaw>(&text).unwrap(), law);
}
