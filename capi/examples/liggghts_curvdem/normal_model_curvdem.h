/* curvdem's Hertz–Mindlin as a LIGGGHTS-PUBLIC 3.8 normal model: `model curvdem`.
 *
 * Copied into LIGGGHTS' src/ by scripts/liggghts_from_source.sh (Make.sh picks up every
 * normal_model_*.h); compiled against capi/include/curvdem.h and linked with libcurvdem_c.a.
 * Written for this project against LIGGGHTS' documented contact-model interface (the
 * NORMAL_MODEL(...) registration and the NormalModelBase hooks); no LIGGGHTS code is copied.
 *
 *   pair_style gran model curvdem tangential history surface superquadric
 *   pair_style gran model curvdem tangential history                 (spheres)
 *
 * Per contact i–j with overlap δ = sidata.deltan:
 *  - superquadric pair (surface superquadric): LIGGGHTS supplies the contact point X, the
 *    normal en (from j to i) and the two body points X_i = X − α_i en (on i's surface) and
 *    X_j = X + α_j en (on j's surface) of its line-intersection overlap, with δ = |α_i| + |α_j|.
 *    curvdem_contact_curvatures gives the principal curvatures of each body at its own point
 *    and the angle ω between the ρI directions (paper eq. 9–12 / Appendix 4), and
 *    curvdem_hm_elliptic the elliptical Hertz–Mindlin force and stiffnesses (paper eq. 13–25):
 *    Fn, Kn = Fn/δ, kn = dFn/dδ and the Mindlin ks = (kx + ky)/2. Between the two, as in
 *    curvdem's own loop, curvdem_regularise_curvatures clamps each body's curvatures to
 *    [curvatureFloor / L_max, curvatureCeiling / L_min] (defaults 0.01 and 100, curvdem's;
 *    `curvatureBounds off` skips it; at a blocky grain's face one principal curvature is ~0
 *    and the floor bounds it);
 *  - sphere pair (any other surface model): curvdem_hm_sphere, the same closed form as
 *    LIGGGHTS' `hertz` (Fn = 4/3 E* √R δ^{3/2}, ks = 8 G* √(R δ)); equal to round-off.
 * Damping, Coulomb slip and torques follow `hertz` exactly: γn = −2√(5/6) β √(kn m*),
 * γt = −2√(5/6) β √(ks m*) with β from the coefficient of restitution; LIGGGHTS'
 * `tangential history` uses kt = ks on its stored tangential displacement.
 * Materials: per-type youngsModulus E and poissonsRatio ν, passed as G = E / (2(1 + ν)), ν.
 *
 * Contact point and δ: curvdem's own detection (curvdem_contact) finds the common-normal pair
 * (X_i, X_j) — the normals of both surfaces are parallel to X_j − X_i and δ = |X_j − X_i| is
 * the deepest penetration. LIGGGHTS takes X where the two shape functions balance, en from
 * their gradients at X, and δ along the line through X parallel to en; the surface normals at
 * X_i and X_j are not exactly ±en. Both agree for spheres and to first order in δ/R for
 * superquadrics; the measured difference is in reference/liggghts-source/README.md.
 *
 * Walls (`fix wall/gran`) are refused with an error: use `model hertz` for walls.
 * Any curvdem status other than CURVDEM_OK stops the run with error->one naming the field. */

#ifdef NORMAL_MODEL
NORMAL_MODEL(CURVDEM,curvdem,20)
#else
#ifndef NORMAL_MODEL_CURVDEM_H_
#define NORMAL_MODEL_CURVDEM_H_
#include <cmath>
#include <cstdio>
#include "global_properties.h"
#include "normal_model_base.h"
#include "atom.h"
#include "error.h"
#include "force.h"
#include "curvdem.h"

namespace LIGGGHTS {

namespace ContactModels
{
  class ContactModelBase;

  template<>
  class NormalModel<CURVDEM> : public NormalModelBase
  {
  public:
    NormalModel(LAMMPS * lmp, IContactHistorySetup* hsetup, class ContactModelBase *c) :
      NormalModelBase(lmp, hsetup, c),
      youngs(NULL),
      poisson(NULL),
      betaeff(NULL),
      tangential_damping(true),
      limitForce(false),
      paperMethod(false),
      curvatureBounds(true),
      curvatureFloor(CURVDEM_CURVATURE_FLOOR_FACTOR),
      curvatureCeiling(CURVDEM_CURVATURE_CEILING_FACTOR),
      alpha1_offset(-1),
      alpha2_offset(-1)
    {}

    void registerSettings(Settings & settings)
    {
      settings.registerOnOff("tangential_damping", tangential_damping, true);
      settings.registerOnOff("limitForce", limitForce);
      // off: curvdem's accurate elliptic integrals; on: the paper's closed-form approximations
      settings.registerOnOff("paperMethod", paperMethod, false);
      // on: each body's curvatures clamped to [floor / L_max, ceiling / L_min] as in curvdem's
      // own loop (flat blocky faces, tips); off: the raw curvatures (a face-to-face contact of
      // blocky bodies then stops the run, A/B out of range)
      settings.registerOnOff("curvatureBounds", curvatureBounds, true);
      settings.registerDoubleSetting("curvatureFloor", curvatureFloor, CURVDEM_CURVATURE_FLOOR_FACTOR);
      settings.registerDoubleSetting("curvatureCeiling", curvatureCeiling, CURVDEM_CURVATURE_CEILING_FACTOR);
    }

    inline void postSettings(IContactHistorySetup *, ContactModelBase *cmb)
    {
      // registered by the superquadric surface model (-1 without it)
      alpha1_offset = cmb->get_history_offset("alpha1_offset");
      alpha2_offset = cmb->get_history_offset("alpha2_offset");
      if (cmb->is_wall())
        error->all(FLERR, "model curvdem: wall contacts are not supported; use 'model hertz' in fix wall/gran");
    }

    void connectToProperties(PropertyRegistry & registry)
    {
      registry.registerProperty("youngsModulus", &MODEL_PARAMS::createYoungsModulus, "model curvdem");
      registry.registerProperty("poissonsRatio", &MODEL_PARAMS::createPoissonsRatio, "model curvdem");
      registry.registerProperty("betaeff", &MODEL_PARAMS::createBetaEff, "model curvdem");
      registry.connect("youngsModulus", youngs, "model curvdem");
      registry.connect("poissonsRatio", poisson, "model curvdem");
      registry.connect("betaeff", betaeff, "model curvdem");
    }

    inline double stressStrainExponent() { return 1.5; }

    inline void surfacesIntersect(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
      if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
      if (sidata.is_wall)
        error->one(FLERR, "model curvdem: wall contacts are not supported; use 'model hertz' in fix wall/gran");
      if (!(sidata.deltan >= 0.0))
        error->one(FLERR, "model curvdem: sidata.deltan < 0");

      const int itype = sidata.itype;
      const int jtype = sidata.jtype;
      curvdem_material mat_i, mat_j;
      mat_i.poisson = poisson[itype];
      mat_i.shear_modulus = youngs[itype] / (2.0 * (1.0 + poisson[itype]));
      mat_j.poisson = poisson[jtype];
      mat_j.shear_modulus = youngs[jtype] / (2.0 * (1.0 + poisson[jtype]));

      double fn_contact, kn_secant, kn_tangent, ks;
      bool superquadric_pair = false;
      #ifdef SUPERQUADRIC_ACTIVE_FLAG
      superquadric_pair = sidata.is_non_spherical && atom->superquadric_flag;
      #endif
      if (superquadric_pair)
      {
        #ifdef SUPERQUADRIC_ACTIVE_FLAG
        if (alpha1_offset < 0 || alpha2_offset < 0)
          error->one(FLERR, "model curvdem: superquadric pairs need 'surface superquadric'");
        curvdem_body bi, bj;
        fill_body(sidata.i, bi);
        fill_body(sidata.j, bj);
        const double ai = sidata.contact_history[alpha1_offset];
        const double aj = sidata.contact_history[alpha2_offset];
        curvdem_contact_result c;
        c.touching = 1;
        c.status = 0;
        c.iterations = 0;
        c.delta = sidata.deltan;
        for (int k = 0; k < 3; k++)
        {
          c.normal[k] = -sidata.en[k]; // curvdem: from i to j
          c.point[k] = sidata.contact_point[k];
          c.point_i[k] = sidata.contact_point[k] - ai * sidata.en[k];
          c.point_j[k] = sidata.contact_point[k] + aj * sidata.en[k];
        }
        renormalize(c.normal);
        curvdem_curvature_pair curv;
        check(curvdem_contact_curvatures(&bi, &bj, &c, &curv), "curvdem_contact_curvatures");
        if (curvatureBounds)
        {
          const curvdem_curvature_regularisation reg = { curvatureFloor, curvatureCeiling };
          check(curvdem_regularise_curvatures(&bi, &bj, &reg, &curv), "curvdem_regularise_curvatures");
        }
        curvdem_hm_elliptic_result hm;
        check(curvdem_hm_elliptic(&curv, sidata.deltan, &mat_i, &mat_j,
                                  paperMethod ? CURVDEM_METHOD_PAPER : CURVDEM_METHOD_ACCURATE, &hm),
              "curvdem_hm_elliptic");
        fn_contact = hm.fn;
        kn_secant = hm.kn_secant;
        kn_tangent = hm.kn;
        ks = hm.ks;
        #endif
      }
      else
      {
        curvdem_hm_sphere_result hs;
        check(curvdem_hm_sphere(sidata.radi, sidata.radj, sidata.deltan, &mat_i, &mat_j, &hs),
              "curvdem_hm_sphere");
        fn_contact = hs.fn;
        kn_secant = hs.kn_secant;
        kn_tangent = hs.kn;
        ks = hs.ks;
      }

      // damping as in `hertz`: Sn = dFn/dδ, St = ks (both before unit conversion)
      const double meff = sidata.meff;
      const double sqrtFiveOverSix = 0.91287092917527685576161630466800355658790782499663875;
      const double gamman = -2. * sqrtFiveOverSix * betaeff[itype][jtype] * sqrt(kn_tangent * meff);
      const double gammat = tangential_damping ? -2. * sqrtFiveOverSix * betaeff[itype][jtype] * sqrt(ks * meff) : 0.0;

      const double kn = kn_secant / force->nktv2p;
      const double kt = ks / force->nktv2p;
      double Fn = -gamman * sidata.vn + fn_contact / force->nktv2p;
      if (limitForce && Fn < 0.0) Fn = 0.0;

      sidata.Fn = Fn;
      sidata.kn = kn;
      sidata.kt = kt;
      sidata.gamman = gamman;
      sidata.gammat = gammat;

      i_forces.delta_F[0] += Fn * sidata.en[0];
      i_forces.delta_F[1] += Fn * sidata.en[1];
      i_forces.delta_F[2] += Fn * sidata.en[2];
      j_forces.delta_F[0] -= Fn * sidata.en[0];
      j_forces.delta_F[1] -= Fn * sidata.en[1];
      j_forces.delta_F[2] -= Fn * sidata.en[2];

      #ifdef NONSPHERICAL_ACTIVE_FLAG
      if (sidata.is_non_spherical)
      {
        // the normal force acts at the contact point: torques about both centres
        const double Fi[3] = { Fn * sidata.en[0], Fn * sidata.en[1], Fn * sidata.en[2] };
        double ri[3], rj[3];
        for (int k = 0; k < 3; k++)
        {
          ri[k] = sidata.contact_point[k] - atom->x[sidata.i][k];
          rj[k] = sidata.contact_point[k] - atom->x[sidata.j][k];
        }
        i_forces.delta_torque[0] += ri[1] * Fi[2] - ri[2] * Fi[1];
        i_forces.delta_torque[1] += ri[2] * Fi[0] - ri[0] * Fi[2];
        i_forces.delta_torque[2] += ri[0] * Fi[1] - ri[1] * Fi[0];
        j_forces.delta_torque[0] -= rj[1] * Fi[2] - rj[2] * Fi[1];
        j_forces.delta_torque[1] -= rj[2] * Fi[0] - rj[0] * Fi[2];
        j_forces.delta_torque[2] -= rj[0] * Fi[1] - rj[1] * Fi[0];
      }
      #endif
    }

    void surfacesClose(SurfacesCloseData & scdata, ForceData &, ForceData &)
    {
      if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_NORMAL_MODEL;
    }

    void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

  protected:
    double * youngs;
    double * poisson;
    double ** betaeff;
    bool tangential_damping;
    bool limitForce;
    bool paperMethod;
    bool curvatureBounds;
    double curvatureFloor;
    double curvatureCeiling;
    int alpha1_offset;
    int alpha2_offset;

    // stops the run naming the function, the field and its valid range
    void check(const curvdem_status & s, const char * what)
    {
      if (s.code == CURVDEM_OK) return;
      char msg[256];
      snprintf(msg, sizeof(msg), "model curvdem: %s failed (code %d): field '%s' = %g, valid %s",
               what, (int)s.code, s.field, s.value, s.range);
      error->one(FLERR, msg);
    }

    // |en| is 1 to LIGGGHTS' round-off; curvdem checks | |n| - 1 | <= 1e-9
    static void renormalize(double * n)
    {
      const double m = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (m > 0.0) { n[0] /= m; n[1] /= m; n[2] /= m; }
    }

    #ifdef SUPERQUADRIC_ACTIVE_FLAG
    // LIGGGHTS' superquadric (|x/a|^n2 + |y/b|^n2)^(n1/n2) + |z/c|^n1 = 1 is curvdem's
    // superellipsoid with eps1 = 2/n2 (x-y section), eps2 = 2/n1 (meridian); quaternions are
    // (w, x, y, z), body -> world, in both.
    void fill_body(const int i, curvdem_body & b)
    {
      b.kind = CURVDEM_SHAPE_SUPERELLIPSOID;
      b.shape.rx = atom->shape[i][0];
      b.shape.ry = atom->shape[i][1];
      b.shape.rz = atom->shape[i][2];
      b.shape.eps1 = 2.0 / atom->blockiness[i][1];
      b.shape.eps2 = 2.0 / atom->blockiness[i][0];
      for (int k = 0; k < 3; k++) b.position[k] = atom->x[i][k];
      for (int k = 0; k < 4; k++) b.orientation[k] = atom->quaternion[i][k];
    }
    #endif
  };

}

}
#endif
#endif
