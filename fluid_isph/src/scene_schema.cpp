#include "cosim/isph/scene_schema.hpp"

#include "cosim/common/scene_sections.hpp"

namespace cosim::isph {

scene::Key fluid_section_schema() {
  using scene::Key;
  std::vector<Key> keys = scene::partner_keys("fluid");
  keys.push_back(Key::number("density").unit("kg/m^3").above(0).fallback("1000").meaning(
      "fluid density rho_f"));
  keys.push_back(Key::number("kinematic_viscosity")
                     .unit("m^2/s")
                     .at_least(0)
                     .fallback("1e-6")
                     .meaning("molecular kinematic viscosity nu_w"));
  keys.push_back(
      Key::number("particle_spacing")
          .unit("m")
          .at_least(0)
          .fallback("0")
          .meaning("initial particle spacing dx (required by isph when `regions` is not empty)"));
  keys.push_back(
      Key::section_list("regions",
                        {
                            Key::vector("min").unit("m").required().meaning("lower corner"),
                            Key::vector("max").unit("m").required().meaning("upper corner"),
                            Key::vector("velocity")
                                .unit("m/s")
                                .fallback("0")
                                .meaning("initial velocity of the region's water (a jet, a "
                                         "splash)"),
                            Key::number("jitter").at_least(0).at_most(0.5).fallback("0").meaning(
                                "displacement of each lattice point by up to this "
                                "fraction of dx along each axis (uniform, the same "
                                "on every run): a disordered start"),
                        })
          .fallback("[]")
          .meaning("boxes filled with fluid particles on a lattice of spacing dx"));
  keys.push_back(Key::choice("kernel", {"wendland_c2", "cubic_spline", "quintic_spline"})
                     .fallback("wendland_c2")
                     .meaning("smoothing kernel W"));
  keys.push_back(Key::number("smoothing_ratio")
                     .above(0.5)
                     .at_most(3)
                     .fallback("1.3")
                     .meaning("smoothing length h / dx"));
  keys.push_back(Key::boolean("adaptive_smoothing")
                     .fallback("true")
                     .meaning("in porous media (fluid.porous_zones or solids) each particle's "
                              "smoothing length follows its volume m / (eps rho), up to twice "
                              "the lattice's, so that fluid thinned by a bed or a porous layer "
                              "keeps its neighbours (pairs use the mean h); clear water keeps one "
                              "h either way"));
  keys.push_back(
      Key::number("relaxation")
          .at_least(0)
          .at_most(1)
          .fallback("0.2")
          .meaning("alpha of the density-relaxation source term (Eq. 20) per step of the flow's "
                   "own time scale (the smaller of the CFL step and 0.25 sqrt(h/g)): a shorter "
                   "step dt uses alpha dt over that step, so the relaxation acts at one rate "
                   "whatever the step; left out, 0.2 with the corrected pressure gradient and "
                   "0.5 with Eq. 14 (docs/fluid.md)"));
  keys.push_back(Key::number("relaxation_time")
                     .unit("s")
                     .at_least(0)
                     .fallback("0")
                     .meaning("when > 0, replaces `relaxation`: alpha = dt / relaxation_time at "
                              "every step (at most 1), so the density relaxation acts at the "
                              "same rate whatever the step (docs/fluid.md)"));
  keys.push_back(
      Key::number("free_surface_threshold")
          .above(0)
          .at_most(1)
          .fallback("0.97")
          .meaning(
              "a particle whose density falls below this fraction of its reference is on the free "
              "surface (p = 0)"));
  keys.push_back(Key::number("cfl").above(0).at_most(1).fallback("0.25").meaning(
      "CFL number of the stable step dt <= cfl h / v_max"));
  keys.push_back(Key::number("max_speed")
                     .unit("m/s")
                     .at_least(0)
                     .fallback("0")
                     .meaning("a fluid particle faster than this stops the run with a state dump; "
                              "0: ten times the largest of the free-fall speed over the tank "
                              "height, the initial speeds and the walls' speeds"));
  keys.push_back(
      Key::number("shifting")
          .at_least(0)
          .at_most(2)
          .fallback("0.25")
          .meaning("Fickian particle shifting coefficient A: each particle moves down the "
                   "gradient of the particle concentration by D grad C, D = A dx^2 per step of "
                   "the flow's own time scale (docs/fluid.md; D is capped at 0.4 dx^2, above "
                   "which shifting itself is unstable); 0: off"));
  keys.push_back(
      Key::choice("shifting_distance", {"flow_step", "travelled"})
          .fallback("flow_step")
          .meaning("how far shifting moves a particle in a step dt: flow_step: A dx^2 times dt "
                   "over the flow's own step (the smaller of the CFL step and 0.25 sqrt(h/g)), "
                   "so a step cut shorter shifts in proportion; travelled: A dx |v| dt, in "
                   "proportion to the distance the particle moved (Skillen et al. 2013), zero "
                   "at rest"));
  keys.push_back(
      Key::choice("pressure_gradient", {"corrected", "symmetric"})
          .fallback("corrected")
          .meaning("corrected: kernel-renormalized pressure differences, exact for linear fields "
                   "at walls and the free surface and unaffected by the disorder of the "
                   "particles; symmetric: Eq. 14, whose pairs conserve momentum exactly but "
                   "whose error grows like p / dx (docs/fluid.md). "
                   "fluid.interaction.momentum: conservative takes symmetric"));
  keys.push_back(
      Key::choice("wall_pressure", {"extrapolated", "solved"})
          .fallback("extrapolated")
          .meaning("extrapolated: the fluid's rows carry the Neumann condition dp/dn = rho0 g.n "
                   "and the wall particles take the fluid's pressure plus the hydrostatic "
                   "difference (docs/fluid.md); solved: the wall particles are unknowns of the "
                   "PPE (Asai et al. 2012)"));
  keys.push_back(
      Key::choice("surface_pressure", {"half_layer", "zero"})
          .fallback("half_layer")
          .meaning("Dirichlet value of the free-surface particles: rho0 |g| dx / 2, the weight "
                   "of the half spacing of water above a surface particle's centre, or zero "
                   "(the whole field dx / 2 of water too low; under Eq. 14 the half layer's "
                   "push at the surface also holds up the surface particles, which p = 0 "
                   "leaves short of support: still water compresses, docs/fluid.md)"));
  keys.push_back(Key::boolean("viscosity")
                     .fallback("true")
                     .meaning("compute the viscous term (Eq. 15) with kinematic_viscosity"));
  keys.push_back(
      Key::number("smagorinsky")
          .at_least(0)
          .fallback("0")
          .meaning("sub-particle-scale turbulence: Smagorinsky constant C_s (about 0.12); 0: off"));
  keys.push_back(Key::integer("boundary_layers")
                     .at_least(1)
                     .fallback("3")
                     .meaning("layers of boundary particles at walls and the gate"));
  keys.push_back(
      Key::section(
          "ppe",
          {
              Key::choice("solver", {"auto", "cholmod", "umfpack", "cg_jacobi", "cg_ic", "bicgstab",
                                     "cg_amg"})
                  .fallback("auto")
                  .meaning("pressure Poisson solver: SuiteSparse direct (cholmod, "
                           "umfpack), Eigen iterative, or CG with hypre's BoomerAMG (cg_amg); "
                           "auto: cg_amg above 20,000 fluid particles where the build has "
                           "hypre, cg_ic below (docs/performance.md)"),
              Key::number("tolerance")
                  .above(0)
                  .fallback("1e-4")
                  .meaning("relative residual of iterative solvers"),
              Key::integer("max_iterations")
                  .at_least(1)
                  .fallback("2000")
                  .meaning("iteration limit of iterative solvers; reaching it stops the run"),
              Key::boolean("reuse_hierarchy")
                  .fallback("true")
                  .meaning("cg_amg: keep the multigrid hierarchy over the next steps until "
                           "the extra CG iterations it costs add up to about one setup "
                           "(docs/performance.md); false: a new one every step"),
          })
          .meaning("The pressure Poisson equation (Eq. 20)."));
  keys.push_back(
      Key::section_list("porous_zones",
                        {
                            Key::vector("min").unit("m").required().meaning("lower corner"),
                            Key::vector("max").unit("m").required().meaning("upper corner"),
                            Key::number("porosity").above(0).at_most(1).required().meaning("eps"),
                            Key::number("d50").unit("m").above(0).required().meaning(
                                "mean grain diameter D50 (Eqs. 9-10)"),
                        })
          .fallback("[]")
          .meaning("fixed porous media (Akbari's unified equation); none: clear fluid"));
  keys.push_back(Key::integer("porosity_smoothing")
                     .at_least(1)
                     .at_most(10)
                     .fallback("1")
                     .meaning("kernel-smoothing passes of the porous zones' porosity (each widens "
                              "the transition at a "
                              "zone face by about one kernel radius)"));
  keys.push_back(
      Key::number("porous_face_width")
          .at_least(0)
          .at_most(10)
          .fallback("2.5")
          .meaning("width, in particle spacings, of the linear ramp of a porous zone's porosity "
                   "across each face (the zone's eps averaged over a square, in 3D a cube, of "
                   "this side; before the kernel smoothing): particles that cross a face then "
                   "change their porosity gradually, where a jump moves the target density of "
                   "a whole lattice row in one step (docs/fluid.md); 0: a sharp face"));
  keys.push_back(Key::section("resistance",
                              {
                                  Key::number("alpha_c").above(0).fallback("200").meaning(
                                      "linear resistance constant (Eq. 9)"),
                                  Key::number("beta_c").above(0).fallback("1.1").meaning(
                                      "nonlinear resistance constant (Eq. 10)"),
                                  Key::choice("form", {"eq6", "volume_averaged", "varans"})
                                      .fallback("eq6")
                                      .meaning("eq6: the resistance as Eq. 6 prints it (eps "
                                               "times the volume-averaged one at the same "
                                               "constants); volume_averaged: Eq. 6's resistance "
                                               "over eps, the steady balance of the VARANS "
                                               "equations (Liu et al. 1999) in which 200 and "
                                               "1.1 were calibrated; varans: those equations "
                                               "in full, Eq. 6 with its pressure, gravity and "
                                               "drag-reaction terms times eps (the same steady "
                                               "balance, with the VARANS inertia)"),
                              })
                     .meaning("Akbari's porous resistance constants."));
  keys.push_back(
      Key::section(
          "interaction",
          {
              Key::choice("drag", {"akbari", "ergun_wen_yu", "blended", "none"})
                  .required()
                  .meaning("drag on the solids and its reaction on the fluid: akbari (Eq. 38, "
                           "the resistance constants above; no viscous drag as eps -> 1), "
                           "ergun_wen_yu (Eqs. 34-36, Schiller-Naumann C_d, switched at eps = "
                           "0.8), blended (the same two, blended smoothly across 0.8)"),
              Key::choice("buoyancy", {"archimedes", "pressure_gradient", "none"})
                  .required()
                  .meaning("archimedes: Eq. 26, rho_f V_s g scaled by the wetted part of the "
                           "kernel; pressure_gradient: -V_s grad p (zero above the free "
                           "surface by itself). Leave solid.buoyancy out then."),
              Key::choice("momentum", {"eq6", "conservative"})
                  .fallback("eq6")
                  .meaning("eq6: the fluid's momentum as Akbari's Eq. 6 has it (weight m g / "
                           "eps standing for the solids' buoyancy, pressure and drag reaction "
                           "over eps C_r): fluid plus solids do not conserve momentum; "
                           "conservative: weight m g, C_r = 1, the whole pressure force of the "
                           "particle's bulk volume, and the reaction of the solids' drag and "
                           "buoyancy: momentum changes only by gravity and the walls, to "
                           "round-off (docs/coupling.md). Not with fluid.porous_zones, "
                           "fluid.pressure_gradient: corrected or a fluid.resistance.form "
                           "other than eq6"),
              Key::number("porosity_min")
                  .above(0)
                  .at_most(0.9)
                  .fallback("0.3")
                  .meaning("eps is clamped to [porosity_min, 1] (Eqs. 21, 23)"),
              Key::number("slab_depth")
                  .unit("m")
                  .at_least(0)
                  .fallback("0")
                  .meaning("2D only: depth of the slab each bead stands for; its volume "
                           "fraction in the plane is V_s / depth (docs/coupling.md); 0: the "
                           "bead's diameter"),
              Key::number("coupling_width")
                  .at_least(1)
                  .at_most(4)
                  .fallback("1")
                  .meaning("smoothing length of the kernel that interpolates the fluid at a "
                           "solid and spreads the drag's reaction, over the fluid's: wider "
                           "spreads a bead's own reaction over more fluid, which cuts the "
                           "self-induced velocity it reads back (docs/coupling.md); porosity "
                           "keeps the fluid's kernel"),
              Key::integer("initial_relaxation_iterations")
                  .at_least(0)
                  .fallback("200")
                  .meaning("at the start the fluid particles are moved around the solids "
                           "(projection steps without gravity, velocities reset) until their "
                           "density meets eps rho: at most this many iterations"),
              Key::number("initial_relaxation_tolerance")
                  .above(0)
                  .fallback("0.05")
                  .meaning("the start's relaxation stops once the largest relative density "
                           "error is below this and the mean below a tenth of it; a flow "
                           "through a bed that holds its fluid for the whole run needs a "
                           "tighter start (configs/validation/coupled_packed_bed.yaml)"),
          })
          .meaning("Fluid-solid interaction of the overlap model, computed by the fluid: "
                   "porosity from the solids (Eqs. 21-25), drag and buoyancy on each solid "
                   "with the exact reaction on the fluid. Required when the scene has "
                   "solids; omit it for a fluid-only scene."));
  return Key::section("fluid", std::move(keys))
      .meaning("The fluid partner. Omit the section and no fluid process starts.");
}

}  // namespace cosim::isph
