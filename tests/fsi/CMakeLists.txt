## Tests of the fsi component (the IFEM driver)
# Passive tracer: uniform flow and rigid rotation, two solids; 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_passive_tracer SOURCE passive_tracer.cc
    COMPONENTS fsi MPI ${_np})
endforeach()
# A passive disc carried through the boundaries of a doubly periodic box
# comes back to its start after one period (exact path and area), on the
# uniform mesh and refined near the disc; 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_periodic_tracer SOURCE periodic_tracer.cc
    COMPONENTS fsi MPI ${_np})
endforeach()
# Momentum of fluid + solid in a periodic box: zero while a deformed disc
# relaxes, (rho_s - rho_f) V0 g t under gravity.
ifem_add_test(NAME fsi_momentum SOURCE momentum.cc COMPONENTS fsi)
# Interactions/Terms in every coupling scheme: two discs under a Morse
# attraction approach as mirror images; a counting term is evaluated once
# per coupling iteration, ends each step once and is restored from a
# checkpoint; 1, 2 and 3 ranks print the same numbers (the stored output).
foreach(_np 1 2 3)
  ifem_add_test(NAME fsi_interactions SOURCE interactions.cc COMPONENTS fsi
    MPI ${_np} NUMDIFF_REL 1e-8 NUMDIFF_ABS 1e-12)
endforeach()
# Electrophoresis (Eq. 15) with the field solved by the driver: a charged
# disc between plate electrodes moves as the same disc under the equivalent
# gravity; the term without an Electric field is refused; 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_electrophoresis SOURCE electrophoresis.cc
    COMPONENTS fsi MPI ${_np})
endforeach()
# Electric field/Solid media: a conducting slab across the y-periodic box
# mixes the cells' conductivity by its spread volume fraction; the 1d
# current against the sharp slab's (first order in h, 3 % on 64^2).
foreach(_np 1 2)
  ifem_add_test(NAME fsi_solid_media SOURCE solid_media.cc COMPONENTS fsi
    MPI ${_np})
endforeach()
# Electro-osmotic slip (Eq. 17) with the field solved by the driver and no
# solids: plug flow -eps zeta E / mu in an open channel (1e-8), the return
# flow u_s [1 - (3/2)(1 - 4 y^2/H^2)] of a closed one (1 %), the bad
# entries; 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_electro_osmosis SOURCE electro_osmosis.cc
    COMPONENTS fsi MPI ${_np})
endforeach()
# Interactions/wall: a stiff disc pushed by gravity toward a straight wall
# (a channel's bottom) and toward a curved one (the boundary of a circular
# domain, refined near the disc) stops at the gap where the wall's force
# balances its weight, within 1.5 % (measured -0.8 %, -0.7 %). 2 ranks
# (the same checks; several minutes on a loaded machine): benchmark.
foreach(_case channel circle)
  ifem_add_test(NAME fsi_wall_gap_${_case} SOURCE wall_gap.cc
    COMPONENTS fsi PROGRAM fsi_wall_gap ARGS ${_case} MPI 1)
  ifem_add_test(NAME fsi_wall_gap_${_case} SOURCE wall_gap.cc
    COMPONENTS fsi PROGRAM fsi_wall_gap ARGS ${_case} MPI 2
    LABELS benchmark)
endforeach()
# The disc-in-cavity scene, coarse, 20 steps: regression against the stored
# output; 1 and 2 ranks compare with the same file.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_disc_cavity SOURCE disc_cavity.cc COMPONENTS fsi
    MPI ${_np} ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
    NUMDIFF_REL 1e-6 NUMDIFF_ABS 1e-9)
endforeach()
# Bad input stops before any work, naming the entry.
ifem_add_prm_test(NAME fsi_bad_solid_name PRM bad_solid_name.prm
  EXPECT_FAILURE "FSI/Solids: 'Mesh' is the name of a top-level subsection")
ifem_add_prm_test(NAME fsi_bad_solid_outside
  PRM ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  ARGS --set "disc/Mesh/Grid arguments=0.9, 0.5 : 0.2 : false"
    --set "disc/Solid/Monitor points="
  EXPECT_FAILURE "a solid lies .partly. outside the fluid domain at t = 0")
ifem_add_prm_test(NAME fsi_bad_coupling_scheme
  PRM ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  ARGS --set "FSI/Coupling scheme=fully-implicit"
  EXPECT_FAILURE "Coupling scheme")
ifem_add_prm_test(NAME fsi_bad_matrix_free_operator
  PRM ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  ARGS --set "FSI/Coupling scheme=implicit" --set "Linear solver/Method=gmres"
    --set "Linear solver/Operator=matrix-free" --set "Output/Write fields=false"
  EXPECT_FAILURE "Linear solver/Operator = matrix-free does not take a coupling term")
# Stability edges (doc/fsi_scenes.md, stability map; 16x16 fluid, T = 0.5).
# "Bounded" is checked by tests/fsi/run_checks.cc from statistics.csv: the
# run reaches its End time (the driver stops a run in which a solid node
# gets faster than FSI/Maximum velocity = 2, twice the lid), the disc's rms
# speed sqrt(2 KE / (rho_s V)) stays below the lid's 1 and |dV/V| below
# 1e-2 at every step, and the disc's centroid moves by at least half of
# what the run gives (a run in which nothing moves fails).
set(_coarse --set "Mesh/Global refinements=4" --set "disc/Mesh/Global refinements=2"
  --set "Time stepping/End time=0.5" --set "Output/Write fields=false"
  --set "FSI/Maximum velocity=2")
set(_bounded --speed disc=1 --below disc_volume_change=1e-2)
# The explicit step at the edge of its range (rho_s = rho_f, shear modulus
# 10, dt 0.01) stays bounded (rms speed <= 0.48, |dV/V| <= 4.4e-3, moved
# 0.030) ...
ifem_add_test(NAME fsi_explicit_edge SOURCE run_checks.cc COMPONENTS fsi
  PROGRAM fsi_run_checks
  ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
    ${_coarse} --set "disc/Solid/Shear modulus=10"
    --set "Time stepping/Time step=0.01" --end 0.5 ${_bounded}
    --moved disc=0.015)
# ... and past it (rho_s = 10 rho_f: the added-mass instability) it stops
# with a message that names the step and the variant to try.
ifem_add_prm_test(NAME fsi_explicit_past_edge
  PRM ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  ARGS ${_coarse} --set "disc/Solid/Density=10"
    --set "Time stepping/Time step=0.01"
  EXPECT_FAILURE "fsi: step [0-9]+ .from t = .*Coupling scheme = explicit.*Try FSI/Coupling scheme = subiterated")
# The sub-iterated coupling where the explicit step fails at once
# (rho_s = 100 rho_f; the explicit step stops in its second step): it stays
# bounded (rms speed <= 0.0038, |dV/V| <= 2e-6, moved 1.6e-4: the dense
# disc hardly starts in 0.1), at the cost of ~40-70 Aitken iterations per
# step.
ifem_add_test(NAME fsi_subiterated_edge SOURCE run_checks.cc COMPONENTS fsi
  PROGRAM fsi_run_checks
  ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
    ${_coarse} --set "disc/Solid/Density=100"
    --set "Time stepping/Time step=0.01" --set "Time stepping/End time=0.1"
    --set "FSI/Coupling scheme=subiterated" --set "FSI/Max sub-iterations=200"
    --set "FSI/Sub-iteration absolute tolerance=1e-6"
    --end 0.1 ${_bounded} --moved disc=8e-5)
# The semi-implicit coupling (the solid's excess mass in the fluid's mass
# term) where the explicit step fails at once: rho_s = 10 rho_f and
# rho_s = 100 rho_f, dt 0.01, to T = 0.5, one fluid solve per step: bounded
# (rms speed <= 0.040 and 0.0095, |dV/V| <= 6e-5, moved 0.011 and 0.0022).
set(_moved_10 5e-3)
set(_moved_100 1e-3)
foreach(_rho 10 100)
  ifem_add_test(NAME fsi_semi_implicit_edge_rho${_rho} SOURCE run_checks.cc
    COMPONENTS fsi PROGRAM fsi_run_checks
    ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
      ${_coarse} --set "disc/Solid/Density=${_rho}"
      --set "Time stepping/Time step=0.01"
      --set "FSI/Coupling scheme=semi-implicit" --end 0.5 ${_bounded}
      --moved disc=${_moved_${_rho}})
endforeach()
# FSI/Force solids must name solids of FSI/Solids.
ifem_add_prm_test(NAME fsi_bad_interaction_term
  PRM ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  ARGS --set "Interactions/Terms=moorse"
  EXPECT_FAILURE "Interactions/Terms: 'moorse' is not a known force term .known: .*morse.*")
ifem_add_prm_test(NAME fsi_interaction_term_not_in_file
  PRM ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  ARGS --set "Interactions/Terms=morse"
  EXPECT_FAILURE "Interactions/Terms: the subsection 'morse' was not declared")
ifem_add_prm_test(NAME fsi_bad_force_solids
  PRM ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  ARGS --set "FSI/Force solids=flag"
  EXPECT_FAILURE "FSI/Force solids: 'flag' is not one of FSI/Solids")
# Checkpoint/restart: 12 steps = 6 + restart + 6 (statistics.csv, every
# column but the wall time), explicit and semi-implicit, 1 and 2 ranks; the
# 2-rank run also continues a 1-rank FSI1 checkpoint (a fixture), and a
# 1-rank run a 2-rank one.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_restart SOURCE restart.cc COMPONENTS fsi MPI ${_np}
    ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
    ${CMAKE_CURRENT_BINARY_DIR}/fsi_restart_shared
    ${CMAKE_SOURCE_DIR}/prm/turek_hron_fsi1.prm)
endforeach()
set_tests_properties(fsi_restart.mpirun1 PROPERTIES
  FIXTURES_SETUP fsi_restart_1_rank)
set_tests_properties(fsi_restart.mpirun2 PROPERTIES
  FIXTURES_REQUIRED fsi_restart_1_rank FIXTURES_SETUP fsi_restart_2_ranks)
# ... and a 2-rank FSI1 checkpoint continued on 1 rank.
ifem_add_test(NAME fsi_restart_from_2_ranks SOURCE restart.cc COMPONENTS fsi
  PROGRAM fsi_restart ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  ${CMAKE_CURRENT_BINARY_DIR}/fsi_restart_shared
  ${CMAKE_SOURCE_DIR}/prm/turek_hron_fsi1.prm from-2-ranks)
set_tests_properties(fsi_restart_from_2_ranks PROPERTIES
  FIXTURES_REQUIRED "fsi_restart_1_rank;fsi_restart_2_ranks")
# The field series (fluid, solid, electric field; hdf5 and vtu) continued
# at a restart; 1 and 2 ranks.
ifem_add_test(NAME fsi_hdf5_restart SOURCE hdf5_restart.cc COMPONENTS fsi
  ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm)
ifem_add_test(NAME fsi_hdf5_restart SOURCE hdf5_restart.cc COMPONENTS fsi MPI 2
  ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm)
# The implicit elastic coupling term (FSI/Coupling scheme = implicit): its
# block forces sum to the spread -f_int(d(u)) and its block Jacobian equals
# a finite difference of the spread elastic force w.r.t. the fluid
# velocity; 2d and 3d, hanging nodes, a clamped Q2 solid; 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_implicit_jacobian SOURCE implicit_jacobian.cc
    COMPONENTS fsi MPI ${_np})
endforeach()
# Mesh/Grid generator = turek_hron_channel: area and boundary lengths of
# the benchmark's 2.5 x 0.41 channel, conforming.
ifem_add_test(NAME fsi_turek_hron_mesh SOURCE turek_hron_mesh.cc
  COMPONENTS base)
# The implicit coupling where the explicit step fails (the stability map in
# doc/fsi_scenes.md): a stiff disc (shear modulus 1e4, 1000 times the
# explicit edge; rho_s = 10 rho_f) at dt 0.01 to T = 0.5 stays bounded
# (rms speed <= 0.051, |dV/V| <= 2e-8, moved 0.016) ...
ifem_add_test(NAME fsi_implicit_stiff SOURCE run_checks.cc COMPONENTS fsi
  PROGRAM fsi_run_checks
  ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
    ${_coarse} --set "disc/Solid/Shear modulus=1e4"
    --set "disc/Solid/Density=10" --set "Time stepping/Time step=0.01"
    --set "FSI/Coupling scheme=implicit" --end 0.5 ${_bounded}
    --moved disc=8e-3)
# ... where explicit and semi-implicit stop in their third step.
foreach(_scheme explicit semi-implicit)
  ifem_add_prm_test(NAME fsi_${_scheme}_stiff_fails
    PRM ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
    ARGS ${_coarse} --set "disc/Solid/Shear modulus=1e4"
      --set "disc/Solid/Density=10" --set "Time stepping/Time step=0.01"
      --set "FSI/Coupling scheme=${_scheme}"
    EXPECT_FAILURE "fsi: step [0-9]+ .from t = .*Coupling scheme = ${_scheme}")
endforeach()
# Turek-Hron FSI1 (prm/turek_hron_fsi1.prm, implicit coupling, Q2 flag),
# coarse: fluid level 1 with one box over cylinder, wake and flag refined
# twice (h 0.0125 at the flag; the .prm's finer boxes are for the benchmark
# run below), 35 x 2 flag, dt 0.05 to T = 3. The expectations are this
# set-up's own values at t = 3, within 2 % (drag 17.70) and 3 % (A_ux
# 0.1079e-3, A_uy 0.885e-3), and the drag steady (it changes by 1.5 % over
# the last fifth). What they rest on: the same .prm at the benchmark's
# resolution meets the published band (fsi_turek_hron_fsi1: drag +1.85 %,
# A_uy +0.22 %); here the IFEM flag is as thick as the kernel, so drag is
# +24 % and A_uy +8 % of the published 14.295 and 0.8209e-3. A flag at rest
# (A = 0), one swept away without elasticity (A_ux ~ 0.1) and a blown-up
# step fail. The flag still swings slowly about its steady state at t = 3
# (A_uy 0.90e-3 at t = 3.2, 0.83e-3 at t = 4, drag within 0.2 %): the A
# expectations hold for T = 3 only.
ifem_add_test(NAME fsi_turek_hron_fsi1_coarse SOURCE run_checks.cc
  COMPONENTS fsi PROGRAM fsi_run_checks ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_fsi1.prm
    --set "Mesh/Global refinements=1"
    --set "Mesh/Local refinement boxes=0.1, 0.1 : 0.7, 0.3 : 2"
    --set "flag/Mesh/Grid arguments=35, 2 : 0.25, 0.19 : 0.6, 0.21 : true"
    --set "Time stepping/Time step=0.05"
    --set "Time stepping/End time=3" --set "Output/Write fields=false"
    --set "Output/Output directory=fsi1_coarse" --end 3
    --check drag=17.70:0.35 --check A_ux=0.1079e-3:0.0032e-3
    --check A_uy=0.885e-3:0.027e-3 --steady drag:0.02)
# A lagged Jacobian kept across the implicit coupling's new elastic term
# (Jacobian reuse over coupling) with MUMPS gives the solution of a fresh
# Jacobian with KLU (FSI1, level 1, 10 steps), with fewer Jacobian
# assemblies and factorizations (the fluid timer's "assemble Jacobian"
# calls: 10 against 20, checked below 3/4) and more Newton iterations (40
# against 20); 1 and 2 ranks print the same.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_solver_lagged_jacobian SOURCE solver_lagged_jacobian.cc
    COMPONENTS fsi MPI ${_np} ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_fsi1.prm
    NUMDIFF_REL 1e-5)
endforeach()
# The full-accuracy run (label benchmark) on the .prm as shipped (h 0.0016
# at flag and cylinder, 140 x 8 flag, dt 0.04, T = 5; 938 s loaded): A_uy
# within 5 % and drag within 2 % of the published values, steady (it gives
# drag +1.85 %, A_uy +0.22 %, doc/fsi_scenes.md section 4).
ifem_add_test(NAME fsi_turek_hron_fsi1 SOURCE run_checks.cc
  COMPONENTS fsi PROGRAM fsi_run_checks ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_fsi1.prm
    --set "Output/Write fields=false" --set "Output/Output directory=fsi1"
    --check drag=14.295:0.286 --check A_uy=0.8209e-3:0.041e-3
    --steady drag:0.005
  LABELS benchmark TIMEOUT 7200)
# Turek-Hron FSI2 (prm/turek_hron_fsi2.prm, rho_s = 10 rho_f, periodic;
# label benchmark, ~1.8 h): the A_uy amplitude within 10 % and its
# frequency within 5 % of the published 80.6e-3 and 2.0 Hz over the last
# fifth of the run (t in [6.4, 8]; it gives +4.0 % and -3.3 %,
# doc/fsi_scenes.md section 5).
ifem_add_test(NAME fsi_turek_hron_fsi2 SOURCE run_checks.cc
  COMPONENTS fsi PROGRAM fsi_run_checks ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_fsi2.prm
    --set "Output/Write fields=false" --set "Output/Output directory=fsi2"
    --periodic A_uy=80.6e-3:0.1:2.0:0.05
  LABELS benchmark TIMEOUT 14400)
# Stability edges on the Turek-Hron flag (doc/fsi.md, "Stability map of the
# flag": fluid level 1, the channel at rest, units scaled by 1000 so that
# G = 500 is the benchmark's 0.5e6; the flag released from a bent shape,
# tip 0.02 up). tests/fsi/stability_bounded.cc: the flag's kinetic + strain
# energy never above 1.1 times its initial strain energy (nothing feeds it)
# and |dV/V| <= 1 % at every step, the run reaching its End time, the
# strain energy below 0.9 of its start at some step (the flag moved).
# tests/fsi/stability_flag.prm holds the case (pinned apart from the
# benchmark's .prm).
set(_flag_prm ${CMAKE_CURRENT_SOURCE_DIR}/stability_flag.prm)
set(_flag ${_flag_prm} --solid flag --released 0.9)
# explicit at the edge of its range: the benchmark's flag (G = 500,
# rho_s = rho_f, FSI1) at dt 1e-4 (the elastic-wave limit h_s / c_p =
# 0.005 / 55 = 9e-5), 50 steps: bounded ...
ifem_add_test(NAME stability_flag_explicit_edge SOURCE stability_bounded.cc
  COMPONENTS fsi PROGRAM fsi_stability_bounded
  ARGS ${_flag} --set "FSI/Coupling scheme=explicit"
    --set "flag/Solid/Density=1" --set "flag/Solid/Shear modulus=500"
    --set "Time stepping/Time step=1e-4" --set "Time stepping/End time=5e-3"
    --set "Output/Output directory=stability_flag_explicit_edge")
# ... past it: dt 1e-3 inverts an element in step 2, and the message names
# the step, the scheme and the schemes to try (implicit for a stiff solid);
# rho_s = 10 rho_f (FSI2's ratio) at dt 1e-4: the added-mass instability.
ifem_add_prm_test(NAME stability_flag_explicit_past_edge
  PRM ${_flag_prm} ARGS --set "FSI/Coupling scheme=explicit"
    --set "flag/Solid/Density=1" --set "flag/Solid/Shear modulus=500"
    --set "Time stepping/Time step=1e-3" --set "Time stepping/End time=0.05"
  EXPECT_FAILURE "fsi: step 2 .from t = 0.001, dt = 0.001, Coupling scheme = explicit.: an element of solid 'flag' inverts.*Try FSI/Coupling scheme = subiterated or semi-implicit .stable for large density ratios., implicit .also for stiff solids")
ifem_add_prm_test(NAME stability_flag_explicit_added_mass
  PRM ${_flag_prm} ARGS --set "FSI/Coupling scheme=explicit"
    --set "flag/Solid/Density=10" --set "flag/Solid/Shear modulus=500"
    --set "Time stepping/Time step=1e-4" --set "Time stepping/End time=5e-3"
  EXPECT_FAILURE "fsi: step [0-9]+ .from t = .*Coupling scheme = explicit.: the velocity of solid 'flag' .*the coupling has blown up.*Try FSI/Coupling scheme = subiterated or semi-implicit")
# semi-implicit where the explicit step fails by added mass: FSI2's flag
# (rho_s = 10 rho_f, G = 500) at dt 1e-4, 50 steps: bounded
ifem_add_test(NAME stability_flag_semi_implicit_edge
  SOURCE stability_bounded.cc COMPONENTS fsi PROGRAM fsi_stability_bounded
  ARGS ${_flag} --set "FSI/Coupling scheme=semi-implicit"
    --set "flag/Solid/Density=10" --set "flag/Solid/Shear modulus=500"
    --set "Time stepping/Time step=1e-4" --set "Time stepping/End time=5e-3"
    --set "Output/Output directory=stability_flag_semi_implicit_edge")
# subiterated past the explicit elastic limit: G = 5000, rho_s = rho_f at
# dt 1e-4 (3.5 h_s / c_p: explicit and semi-implicit stop in step 5),
# 7 steps (~30 Aitken iterations each): bounded
ifem_add_test(NAME stability_flag_subiterated_edge
  SOURCE stability_bounded.cc COMPONENTS fsi PROGRAM fsi_stability_bounded
  ARGS ${_flag} --set "FSI/Coupling scheme=subiterated"
    --set "flag/Solid/Density=1" --set "flag/Solid/Shear modulus=5000"
    --set "Time stepping/Time step=1e-4" --set "Time stepping/End time=7e-4"
    --set "Output/Output directory=stability_flag_subiterated_edge")
# implicit: FSI2's flag (rho_s = 10 rho_f, G = 500) at dt 1e-2, 100 times
# the others' limit, 20 steps: bounded, and the flag releases its energy
ifem_add_test(NAME stability_flag_implicit SOURCE stability_bounded.cc
  COMPONENTS fsi PROGRAM fsi_stability_bounded
  ARGS ${_flag} --set "FSI/Coupling scheme=implicit"
    --set "flag/Solid/Density=10" --set "flag/Solid/Shear modulus=500"
    --set "Time stepping/Time step=1e-2" --set "Time stepping/End time=0.2"
    --set "Output/Output directory=stability_flag_implicit")
# Re-entry of a disc through the opposite boundary: mirrored through a
# periodic boundary and at a margin from a wall, exactly; random positions
# reproducible by seed, redrawn clear of another disc; the random state in
# save / load; bad input. 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_re_entry SOURCE re_entry.cc COMPONENTS fsi
    MPI ${_np})
endforeach()
# Rigid solids (FSI/Rigid solids; doc/fsi.md, "Rigid solids"): the rigid
# projection and motion; a free rigid disc in plane Couette flow turns at
# half the shear rate (1 %); two rigid discs under a Morse attraction settle
# at the zero of the pair force of two exact circles (1 %); restart; bad
# input. The shear test on 1 and 2 ranks; the two discs on 2 ranks (2 x 75 s
# of CPU on a loaded machine) with label benchmark.
ifem_add_test(NAME fsi_rigid_projection SOURCE rigid.cc COMPONENTS fsi
  PROGRAM fsi_rigid ARGS projection)
foreach(_np 1 2)
  ifem_add_test(NAME fsi_rigid_shear SOURCE rigid.cc COMPONENTS fsi
    PROGRAM fsi_rigid MPI ${_np} ARGS shear)
endforeach()
ifem_add_test(NAME fsi_rigid_morse SOURCE rigid.cc COMPONENTS fsi
  PROGRAM fsi_rigid MPI 1 ARGS morse)
ifem_add_test(NAME fsi_rigid_morse SOURCE rigid.cc COMPONENTS fsi
  PROGRAM fsi_rigid MPI 2 LABELS benchmark ARGS morse)
ifem_add_test(NAME fsi_rigid_restart SOURCE rigid.cc COMPONENTS fsi
  PROGRAM fsi_rigid ARGS restart)
ifem_add_test(NAME fsi_rigid_bad_input SOURCE rigid.cc COMPONENTS fsi
  PROGRAM fsi_rigid ARGS bad-input)
# Separately named solids that overlap at t = 0 stop before any step,
# naming both: a partial overlap and one inside the other, with a copy of
# a solid (two_solids.prm as given runs).
set(_two ${CMAKE_CURRENT_SOURCE_DIR}/two_solids.prm)
ifem_add_prm_test(NAME fsi_two_solids PRM ${_two})
ifem_add_prm_test(NAME fsi_two_solids_overlap PRM ${_two}
  ARGS --set "big/Mesh/Grid arguments=0.5, 0.75 : 0.2 : false"
  EXPECT_FAILURE "FSI/Solids: the solids 'big' and 'small_2' overlap at t = 0 .the boundary node of 'big' at .* lies in 'small_2'.")
ifem_add_prm_test(NAME fsi_two_solids_inside PRM ${_two}
  ARGS --set "big/Mesh/Grid arguments=0.7, 0.7 : 0.25 : false"
  EXPECT_FAILURE "FSI/Solids: the solids 'small_2' and 'big' overlap at t = 0")
# Copies of one solid (NAME/Copies, doc/fsi.md): positions, angles and
# areas of a list; the aggregates and clusters; the near-contact warning
# once per pair; a seeded packing (the stored output: the same copies on 1
# and 2 ranks).
foreach(_np 1 2)
  ifem_add_test(NAME fsi_copies SOURCE copies.cc COMPONENTS fsi MPI ${_np}
    ARGS ${CMAKE_CURRENT_SOURCE_DIR}/copies.prm NUMDIFF_REL 1e-8
    NUMDIFF_ABS 1e-12)
endforeach()
# Bad copies stop before any work, naming the entry and the copies.
set(_copies ${CMAKE_CURRENT_SOURCE_DIR}/copies.prm)
# (overlap: discs of radius 0.22 at the file's positions 0.4 apart)
ifem_add_prm_test(NAME fsi_copies_overlap PRM ${_copies}
  ARGS --set "disc/Mesh/Grid arguments=0, 0 : 0.22 : false"
  EXPECT_FAILURE "disc/Copies/Positions: the copies 'disc_1' and 'disc_2' overlap")
ifem_add_prm_test(NAME fsi_copies_outside PRM ${_copies}
  ARGS --set "disc/Copies/Positions=0.95, 0.5"
  EXPECT_FAILURE "disc/Copies/Positions: the copy 'disc_1' at .0.95, 0.5. lies .partly. outside the fluid domain")
ifem_add_prm_test(NAME fsi_copies_packing_too_dense PRM ${_copies}
  ARGS --set "disc/Copies/Positions=" --set "disc/Copies/Packing fraction=0.9"
  EXPECT_FAILURE "disc/Copies/Packing fraction = 0.9.*placed [0-9]+ of [0-9]+ copies")
ifem_add_prm_test(NAME fsi_copies_angles PRM ${_copies}
  ARGS --set "disc/Copies/Angles=0"
  EXPECT_FAILURE "disc/Copies/Angles: 1 angles for 3 positions")
ifem_add_prm_test(NAME fsi_copies_unused_seed PRM ${_copies}
  ARGS --set "disc/Copies/Seed=3"
  EXPECT_FAILURE "disc/Copies/Packing box, Packing margin, Packing overlap, Packing attempts, Random rotation and Seed need Packing fraction")
ifem_add_prm_test(NAME fsi_copies_monitor_points PRM ${_copies}
  ARGS --set "disc/Solid/Monitor points=P : 0, 0"
  EXPECT_FAILURE "disc/Solid/Monitor points: a solid with copies has none")
# Equipartition of a rigid disc under the random stress of `Brownian
# motion` (doc/brownian.md): <m_p V^2> = k_B T m_p (1/m_S - 1/M_box), m_S
# the disc's impulse mass measured by one step; 5 % (benchmark; 6000
# steps, about 20 minutes on the idle machine).
ifem_add_test(NAME fsi_brownian_equipartition SOURCE brownian.cc COMPONENTS fsi
  PROGRAM fsi_brownian ARGS 6000 0.05 LABELS benchmark TIMEOUT 7200)
# The rigid penalty's fluctuation: no net force or torque, the covariance
# 2 k_B T (-J) / dt of the penalty's Jacobian (2d, 3d, many seeds).
ifem_add_test(NAME fsi_rigid_fluctuation SOURCE rigid_fluctuation.cc
  COMPONENTS fsi)
# The same for a rigid sphere in the triply periodic box (12^3, dt 0.05),
# and its diffusion coefficient MSD / (2 t) against k_B T b, b the sphere's
# steady mobility measured on the same mesh (10 %; benchmark, 3000 steps,
# about 30 minutes on the idle machine).
ifem_add_test(NAME fsi_brownian_sphere SOURCE brownian.cc COMPONENTS fsi
  PROGRAM fsi_brownian ARGS 3000 0.05 1 3d LABELS benchmark TIMEOUT 21600)
# The effective viscosity of a shear cell (Monitors/Effective viscosity
# walls, Eq. 23; doc/fsi_scenes.md, "Suspension viscosity"): without
# suspended matter it is mu to 1e-6 (2d on the scene's mesh, 3d with a skew
# shear direction), bad input named; 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_viscosity_couette SOURCE suspension_viscosity.cc
    COMPONENTS fsi PROGRAM fsi_suspension_viscosity MPI ${_np} ARGS couette)
endforeach()
# One free rigid disc in the cell (prm/suspension_viscosity.prm, phi =
# 0.04, a / h = 14.4, the fe kernel), two steps: (mu_eff / mu - 1) / phi =
# 2.210, asserted in [1.75, 2.25] (Einstein's 2 in 2d within 12.5 %; the
# excess is the kernel's widening of the disc, which falls with h, and the
# walls' confinement, which falls with phi); the disc turns at gamma / 2
# within 5 % (measured -2.3 %, slowed by the walls).
# The first step starts from the disc at rest; the second is steady to
# 1e-5, and is the one averaged (--from 0.1).
set(_visc ${CMAKE_SOURCE_DIR}/prm/suspension_viscosity.prm
  --set "Time stepping/End time=0.1" --set "Output/Write fields=false"
  --set "Output/Output directory=output-viscosity-disc" --from 0.1)
ifem_add_test(NAME fsi_viscosity_disc SOURCE suspension_viscosity.cc
  COMPONENTS fsi PROGRAM fsi_suspension_viscosity MPI 1
  ARGS disc ${_visc} --band 1.75:2.25)
# 2 ranks (label benchmark, 1 min on the loaded machine): the same mu_eff
# to 10 digits, with KLU: MUMPS on 2 ranks stops in the second step with
# INFO(1) = -9 (its workspace estimate) on the disc's dense rigidity block.
ifem_add_test(NAME fsi_viscosity_disc SOURCE suspension_viscosity.cc
  COMPONENTS fsi PROGRAM fsi_suspension_viscosity MPI 2 LABELS benchmark
  ARGS disc ${_visc} --band 1.75:2.25
    --set "Linear solver/Direct solver=Amesos_Klu")
# The phi study of doc/fsi_scenes.md, "Suspension viscosity" (label
# benchmark): Einstein's 2 within 10 % at phi = 0.04 (a / h = 28.8: a
# fourth refinement box; measured 2.136), 0.019 and 0.01 (the cell's sides
# scaled by 1.4375 and 2, a / h = 14.4; 2.157, 2.132).
ifem_add_test(NAME fsi_viscosity_disc_phi04 SOURCE suspension_viscosity.cc
  COMPONENTS fsi PROGRAM fsi_suspension_viscosity LABELS benchmark
  TIMEOUT 7200
  ARGS disc ${_visc} --band 1.8:2.2 --boxes 4
    --set "disc/Mesh/Global refinements=6")
foreach(_phi_cell 02:1.4375 01:2)
  string(REPLACE ":" ";" _c ${_phi_cell})
  list(GET _c 0 _phi)
  list(GET _c 1 _cell)
  ifem_add_test(NAME fsi_viscosity_disc_phi${_phi} SOURCE suspension_viscosity.cc
    COMPONENTS fsi PROGRAM fsi_suspension_viscosity LABELS benchmark
    TIMEOUT 3600
    ARGS disc ${_visc} --band 1.8:2.2 --cell ${_cell})
endforeach()
# ... and phi = 0.01 at a / h = 28.8: 2.064 (the phi -> 0 intercept falls
# from 2.105 at a / h = 14.4 to 2.040 here).
ifem_add_test(NAME fsi_viscosity_disc_phi01_fine SOURCE suspension_viscosity.cc
  COMPONENTS fsi PROGRAM fsi_suspension_viscosity LABELS benchmark
  TIMEOUT 7200
  ARGS disc ${_visc} --band 1.8:2.2 --cell 2 --boxes 4
    --set "disc/Mesh/Global refinements=6")
# A thin immersed obstacle (doc/benchmarks.md): the drag of the plate of
# prm/thin_plate_channel.prm (4, 8, 16 fluid cells thick at levels 0, 1, 2)
# against the same plate body-fitted (prm/thin_plate_body_fitted.prm, a
# no-slip hole; 22.332, 22.571, 22.605, 22.589 at levels 0-3: the
# reference is the body-fitted run of the level given, within 0.1 % of
# level 3). The IFEM drag converges at first order (the kernel widens the
# plate by ~h: +27 % at level 0, +14 % at 1); a plate that lets the flow
# through (a soft or unclamped one) fails the leak bound, one whose force
# does not converge fails the order. Levels 0, 1 (~1 min) ...
ifem_add_test(NAME fsi_thin_plate SOURCE thin_plate.cc COMPONENTS fsi
  TIMEOUT 1200
  ARGS ${CMAKE_SOURCE_DIR}/prm/thin_plate_channel.prm
    ${CMAKE_SOURCE_DIR}/prm/thin_plate_body_fitted.prm
    --levels 0,1 --reference-level 1 --min-order 0.8 --max-error 0.16
    --max-leak 1e-4)
# ... and levels 0, 1, 2 against the level 2 reference (label benchmark,
# ~8 min).
ifem_add_test(NAME fsi_thin_plate_levels SOURCE thin_plate.cc COMPONENTS fsi
  PROGRAM fsi_thin_plate LABELS benchmark TIMEOUT 3600
  ARGS ${CMAKE_SOURCE_DIR}/prm/thin_plate_channel.prm
    ${CMAKE_SOURCE_DIR}/prm/thin_plate_body_fitted.prm
    --levels 0,1,2 --reference-level 2 --min-order 0.8 --max-error 0.08
    --max-leak 1e-4)
