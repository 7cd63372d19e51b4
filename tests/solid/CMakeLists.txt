ifem_add_test(NAME solid_materials SOURCE materials.cc COMPONENTS solid)

# .prm runs through a runner linked with the solid problem's components
# only (base, solid, physics, solid_problem; the same registry and exit
# codes as build/ifem); --check compares statistics.csv columns of
# the last row with an expected value.
# CSM1/CSM2 (Turek & Hron 2006): published ux(A), uy(A), 1 % bands.
ifem_add_test(NAME solid_csm1 SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_csm1.prm
       --check A_ux=-7.187e-3:0.072e-3 --check A_uy=-66.10e-3:0.66e-3)
ifem_add_test(NAME solid_csm2 SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_csm2.prm
       --check A_ux=-0.469e-3:0.0047e-3 --check A_uy=-16.97e-3:0.17e-3)
# Cook's membrane (prm/cook_membrane.prm, the code-gallery setup), 8 x 8 Q2:
# the published 14.30 mm (reference-values.md), and 1 and 2 ranks agree
# with the serial value to solver tolerance.
ifem_add_test(NAME solid_cook_coarse SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/cook_membrane.prm
       --set "Mesh/Grid arguments=8, 8, 1 : 0, 0, -0.5 : 1, 1, 0.5 : true"
       --set "Output/Write fields=false"
       --check tip_uy=14.30:0.01 --check tip_uy=14.299878:2e-6)
ifem_add_test(NAME solid_cook_coarse MPI 2 SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/cook_membrane.prm
       --set "Mesh/Grid arguments=8, 8, 1 : 0, 0, -0.5 : 1, 1, 0.5 : true"
       --check tip_uy=14.30:0.01 --check tip_uy=14.299878:2e-6)
# Cook in exact plane strain, 2d 8 x 8 Q2: a regression of this code's
# own result (13.59 mm converged, doc/solid.md).
ifem_add_test(NAME solid_cook_plane_strain SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/cook_plane_strain.prm
       --set "Mesh/Grid arguments=8, 8 : 0, 0 : 1, 1 : true"
       --check tip_uy=13.560581:2e-6)
ifem_add_test(NAME solid_verification SOURCE verification.cc COMPONENTS solid)
ifem_add_test(NAME solid_fsi_force SOURCE fsi_force.cc COMPONENTS solid)
ifem_add_test(NAME solid_fsi_force MPI 2 SOURCE fsi_force.cc COMPONENTS solid)
# The surface loads' nodal forces: exact sums of a traction and of a
# follower pressure, and equilibrium with the elastic force at a static
# solution (also on 2 ranks: every rank computes all of them).
ifem_add_test(NAME solid_surface_loads SOURCE surface_loads.cc COMPONENTS solid)
ifem_add_test(NAME solid_surface_loads MPI 2 SOURCE surface_loads.cc COMPONENTS solid)
# SolidParameters, and the geometry and kinematics the FSI driver uses.
ifem_add_test(NAME solid_fsi_geometry SOURCE fsi_geometry.cc COMPONENTS solid)
# The volume of a cavity (a hollow cell's): exact polygon volumes, det(A)
# under an affine motion, refusals.
ifem_add_test(NAME solid_enclosed_volume SOURCE enclosed_volume.cc COMPONENTS solid)
# Newmark (average acceleration), 10 periods of a released cantilever: the
# energy within 1e-3 and the period within 1 % of Euler-Bernoulli's
# T1 = 3.2757 s (Newmark's period error at T/40 is about 0.2 %).
ifem_add_test(NAME solid_beam_dynamic SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/beam_dynamic.prm
       --set "Output/Write fields=false"
       --check-energy 1e-3 --check-period tip_uy=3.2757:0.033)
# Failures: a Dirichlet value that pushes the top of a block below its
# bottom inverts the elements; the message names the load step and the cell
# and the last good state is on disk. A Newton iteration limit too small for
# Cook's membrane: the message names the load step.
ifem_add_test(NAME solid_inverted_element SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/inverted_block.prm
       --expect-failure "load step 1|inverted element in cell|J = ")
ifem_add_test(NAME solid_newton_failure SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/cook_plane_strain.prm
       --set "Mesh/Grid arguments=4, 4 : 0, 0 : 1, 1 : true"
       --set "Solid/Time integration/Load steps=2"
       --set "Solid/Time integration/Max step halvings=1"
       --set "Solid/Solver/Max Newton iterations=2"
       --expect-failure "load step 1|Newton did not converge|Load steps")
ifem_add_test(NAME solid_csm1 MPI 2 SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_csm1.prm
       --check A_ux=-7.187e-3:0.072e-3 --check A_uy=-66.10e-3:0.66e-3)
# the iterative path: CG + ML AMG gives the direct solver's result
ifem_add_test(NAME solid_cook_cg SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/cook_plane_strain.prm
       --set "Mesh/Grid arguments=8, 8 : 0, 0 : 1, 1 : true"
       --set "Solid/Solver/Linear solver=cg"
       --check tip_uy=13.560581:2e-5)
# generalized-alpha with rho_inf = 1 is non-dissipative too (second order).
ifem_add_test(NAME solid_beam_generalized_alpha SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/beam_dynamic.prm
       --set "Output/Write fields=false"
       --set "Solid/Time integration/Scheme=generalized-alpha"
       --set "Solid/Time integration/Spectral radius=1"
       --check-energy 1e-3 --check-period tip_uy=3.2757:0.033)
# Bad input stops the run before any work with a message naming the entry.
ifem_add_test(NAME solid_input_monitor_outside SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_csm1.prm
       --set "Solid/Monitor points=B : 0.15, 0.2"
       --expect-input-error "Solid/Monitor points: 'B' at (0.15, 0.2) is outside")
ifem_add_test(NAME solid_input_bad_dirichlet SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_SOURCE_DIR}/prm/turek_hron_csm1.prm
       --set "Solid/Dirichlet boundaries=0 : sin(x"
       --expect-input-error "Solid/Dirichlet boundaries")
# 2d plane strain = 3d with u_z = 0: the same templates give the same answer.
ifem_add_test(NAME solid_cook_plane_strain_3d SOURCE run_prm.cc COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/cook_plane_strain_3d.prm
       --check tip_uy=13.560581:2e-6)
# The same failures through build/ifem (exit codes 2 and 1, the messages).
ifem_add_prm_test(NAME solid_exe_inverted_element
  PRM ${CMAKE_CURRENT_SOURCE_DIR}/inverted_block.prm
  EXPECT_FAILURE "load step 1 .*inverted element in cell")
ifem_add_prm_test(NAME solid_exe_input_error
  PRM ${CMAKE_SOURCE_DIR}/prm/turek_hron_csm1.prm
  ARGS --set "Solid/Monitor points=B : 0.15, 0.2"
  EXPECT_FAILURE "input error: Solid/Monitor points: 'B'")
# Problem type = solid with interaction terms: two discs tied by a spring
# term and kept apart by a Lennard-Jones term bounce at least 10 times;
# the total energy (kinetic + strain + Phi_h) stays within 1e-3 and its
# drift is second order in dt (the run at twice the time step).
ifem_add_test(NAME solid_bouncing_discs SOURCE bouncing_discs.cc
  COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/bouncing_discs.prm 0.002)
# The solid problem refuses what it cannot run, naming the entry.
ifem_add_test(NAME solid_input_time_step_differs SOURCE run_prm.cc
  COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/bouncing_discs.prm
       --set "right/Solid/Time integration/Time step=0.001"
       --expect-input-error "right/Solid/Time integration/Time step = 0.001 differs from left's")
ifem_add_test(NAME solid_input_terms_need_newmark SOURCE run_prm.cc
  COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/bouncing_discs.prm
       --set "left/Solid/Time integration/Scheme=generalized-alpha"
       --expect-input-error "left/Solid/Time integration/Scheme = generalized-alpha: a solid problem with")
ifem_add_test(NAME solid_input_solid_output SOURCE run_prm.cc
  COMPONENTS solid_problem
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/bouncing_discs.prm
       --set "left/Output/Output directory=elsewhere"
       --expect-input-error "left/Output/Output directory: the top-level Output decides")
# The bouncing discs to t = 0.2 (through the first encounter) on 1 and 2
# ranks give the same state (this code's values to the 10 digits of
# statistics.csv).
foreach(_np 1 2)
  if(_np EQUAL 1)
    set(_mpi)
  else()
    set(_mpi MPI ${_np})
  endif()
  ifem_add_test(NAME solid_bouncing_discs_short ${_mpi} SOURCE run_prm.cc
    COMPONENTS solid_problem
    ARGS ${CMAKE_CURRENT_SOURCE_DIR}/bouncing_discs.prm
         --set "left/Solid/Time integration/End time=0.2"
         --set "right/Solid/Time integration/End time=0.2"
         --check left_x=-0.5957320454:2e-10
         --check kinetic_energy=0.802995175:2e-9
         --check lennard-jones_energy=-0.01637857389:2e-11)
endforeach()
