## Tests of the fluid component (ifem::fluid).
ifem_add_test(NAME fluid_tau SOURCE tau.cc COMPONENTS base fluid)
# Monitors (drag/lift, dp, point and line probes) on analytic fields.
ifem_add_test(NAME fluid_monitors_poiseuille SOURCE monitors_poiseuille.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_poiseuille SOURCE monitors_poiseuille.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_monitors_3d SOURCE monitors_3d.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_3d SOURCE monitors_3d.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_monitors_flux SOURCE monitors_flux.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_flux SOURCE monitors_flux.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_monitors_bad_input SOURCE monitors_bad_input.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_bad_input SOURCE monitors_bad_input.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_jacobian SOURCE jacobian.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_jacobian SOURCE jacobian.cc COMPONENTS base fluid MPI 2)
# The matrix-free residual (Nonlinear solver/Residual = matrix-free) against
# the FEValues assembly, to round-off, on 1 and 2 ranks.
ifem_add_test(NAME fluid_matrix_free_residual SOURCE matrix_free_residual.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_matrix_free_residual SOURCE matrix_free_residual.cc COMPONENTS base fluid MPI 2)
# GMRES with the residual's finite difference as its operator
# (Linear solver/Operator = matrix-free) against the assembled Jacobian.
ifem_add_test(NAME fluid_matrix_free_operator SOURCE matrix_free_operator.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_matrix_free_operator SOURCE matrix_free_operator.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_convergence_kovasznay_2d SOURCE convergence.cc COMPONENTS base fluid ARGS 2)
ifem_add_test(NAME fluid_convergence_beltrami_3d SOURCE convergence.cc COMPONENTS base fluid ARGS 3)
ifem_add_test(NAME fluid_monitors_cylinder SOURCE monitors_cylinder.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_cylinder SOURCE monitors_cylinder.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_convergence_beltrami_3d_long SOURCE convergence.cc COMPONENTS base fluid ARGS 3 long LABELS benchmark TIMEOUT 3600)
# The cavity scene as shipped, against Ghia's table (reads the NAME.csv line
# probes the driver wrote).
ifem_add_test(NAME fluid_cavity_ghia SOURCE cavity_ghia.cc COMPONENTS base fluid ARGS ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm)
# A coarse cavity as a regression test of the line probe, 1 and 2 ranks
# against the same stored file to 1e-8 (so they agree with each other).
ifem_add_prm_test(NAME fluid_cavity_coarse PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm
  ARGS --set "Mesh/Global refinements=5" --set "Linear solver/Tolerance=1e-12"
  RESULT output-cavity/vertical_centerline.csv
  EXPECTED ${CMAKE_CURRENT_SOURCE_DIR}/fluid_cavity_coarse.csv NUMDIFF_REL 1e-14 NUMDIFF_ABS 1e-8)
ifem_add_prm_test(NAME fluid_cavity_coarse.mpirun2 PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm MPI 2
  ARGS --set "Mesh/Global refinements=5" --set "Linear solver/Tolerance=1e-12"
  RESULT output-cavity/vertical_centerline.csv
  EXPECTED ${CMAKE_CURRENT_SOURCE_DIR}/fluid_cavity_coarse.csv NUMDIFF_REL 1e-14 NUMDIFF_ABS 1e-8)
# A Krylov solve that does not reach its tolerance stops the step with its
# residual history; it is never taken as a Newton step.
ifem_add_prm_test(NAME fluid_linear_solver_failure PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm
  ARGS --set "Mesh/Global refinements=4" --set "Linear solver/Max iterations=3"
  EXPECT_FAILURE "Linear solver: GMRES with .* did not reach the tolerance .* in 3 iterations .*Residual history: 0: .* 3: ")
# Bad input stops before any work, naming the entry.
ifem_add_prm_test(NAME fluid_bad_viscosity PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm
  ARGS --set "Physical properties/Viscosity=-1"
  EXPECT_FAILURE "Viscosity")
ifem_add_prm_test(NAME fluid_bad_velocity_function PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm
  ARGS --set "Boundary conditions/Boundary condition 1/Pressure=sin(q)" --set "Boundary conditions/Boundary condition 1/Type=pressure"
  EXPECT_FAILURE "Boundary conditions/Boundary condition 1/Pressure")
ifem_add_prm_test(NAME fluid_bad_boundary_id PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm
  ARGS --set "Boundary conditions/Boundary condition 1/Boundary ids=7"
  EXPECT_FAILURE "Boundary condition 1/Boundary ids: the mesh has no boundary id 7")
# Debian's Trilinos 13.2 has no Umfpack in Amesos: the Selection allows it,
# the run must stop at parse time naming the entry (not a deal.II assertion).
ifem_add_prm_test(NAME fluid_bad_direct_solver PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm
  ARGS --set "Linear solver/Direct solver=Amesos_Umfpack"
  EXPECT_FAILURE "Linear solver/Direct solver = Amesos_Umfpack")
ifem_add_prm_test(NAME fluid_bad_matrix_free_operator PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm
  ARGS --set "Linear solver/Method=direct" --set "Linear solver/Operator=matrix-free"
  EXPECT_FAILURE "Linear solver/Operator = matrix-free needs Linear solver/Method = gmres")
ifem_add_prm_test(NAME fluid_bad_entry PRM ${CMAKE_CURRENT_SOURCE_DIR}/bad_entry.prm
  EXPECT_FAILURE "Viscosty")
ifem_add_prm_test(NAME fluid_bad_output_format PRM ${CMAKE_CURRENT_SOURCE_DIR}/bad_output_format.prm
  EXPECT_FAILURE "Output format")
ifem_add_prm_test(NAME fluid_bad_output_format_set PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm
  ARGS --set "Output/Output format=vtk"
  EXPECT_FAILURE "Output/Output format=vtk")
# DFG 2D-1 on a coarser mesh (level 3 without the cylinder box): FEATFLOW
# within 1.5 % (cD), 25 % (cL), 1 % (dp), and a regression of the values
# on 1 and 2 ranks. The shipped scene (0.5 %, 5 %, 0.5 %) is a benchmark.
ifem_add_test(NAME fluid_dfg_2d1_coarse SOURCE dfg_check.cc COMPONENTS base fluid
  ARGS 2d1 ${CMAKE_SOURCE_DIR}/prm/dfg_2d1.prm 0.015 0.25 0.01 "Mesh/Global refinements=3" "Mesh/Local refinement boxes="
  NUMDIFF_REL 1e-7)
ifem_add_test(NAME fluid_dfg_2d1_coarse SOURCE dfg_check.cc COMPONENTS base fluid MPI 2
  ARGS 2d1 ${CMAKE_SOURCE_DIR}/prm/dfg_2d1.prm 0.015 0.25 0.01 "Mesh/Global refinements=3" "Mesh/Local refinement boxes="
  NUMDIFF_REL 1e-7)
ifem_add_test(NAME fluid_dfg_2d1 SOURCE dfg_check.cc COMPONENTS base fluid
  ARGS 2d1 ${CMAKE_SOURCE_DIR}/prm/dfg_2d1.prm 0.005 0.05 0.005 LABELS benchmark TIMEOUT 3600)
ifem_add_test(NAME fluid_dfg_2d2 SOURCE dfg_check.cc COMPONENTS base fluid
  ARGS 2d2 ${CMAKE_SOURCE_DIR}/prm/dfg_2d2.prm 7 LABELS benchmark TIMEOUT 14400)
# DFG 3D-1Z (prm/dfg_3d1z.prm, level 2): cD, cL and dp inside the 1996
# bands, 1 and 2 ranks (doc/fluid.md).
ifem_add_test(NAME fluid_dfg_3d1z SOURCE dfg_check.cc COMPONENTS base fluid
  ARGS 3d1z ${CMAKE_SOURCE_DIR}/prm/dfg_3d1z.prm LABELS benchmark TIMEOUT 3600)
ifem_add_test(NAME fluid_dfg_3d1z SOURCE dfg_check.cc COMPONENTS base fluid MPI 2
  ARGS 3d1z ${CMAKE_SOURCE_DIR}/prm/dfg_3d1z.prm LABELS benchmark TIMEOUT 3600)
# The extra lumped mass of NavierStokes::set_extra_mass: (M_fluid + m) a = F
# in a periodic box.
ifem_add_test(NAME fluid_extra_mass SOURCE extra_mass.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_extra_mass SOURCE extra_mass.cc COMPONENTS base fluid MPI 2)
# Checkpoint/restart: N steps = N/2 + restart + N/2 (statistics.csv), with
# hanging nodes, 1 and 2 ranks; a restart with a new dt (variable-step BDF2)
# is exact for a flow linear in t.
ifem_add_test(NAME fluid_restart SOURCE restart.cc COMPONENTS base fluid ARGS ${CMAKE_SOURCE_DIR}/prm/dfg_2d2.prm ${CMAKE_CURRENT_SOURCE_DIR}/restart_new_dt.prm)
ifem_add_test(NAME fluid_restart SOURCE restart.cc COMPONENTS base fluid MPI 2 ARGS ${CMAKE_SOURCE_DIR}/prm/dfg_2d2.prm ${CMAKE_CURRENT_SOURCE_DIR}/restart_new_dt.prm)
# The hdf5 output across a restart with a new dt: one .h5 per output step,
# the .xdmf series continued, u = (t, 0) at every node; 1 and 2 ranks.
ifem_add_test(NAME fluid_hdf5_restart SOURCE hdf5_restart.cc COMPONENTS base fluid ARGS ${CMAKE_CURRENT_SOURCE_DIR}/restart_new_dt.prm)
ifem_add_test(NAME fluid_hdf5_restart SOURCE hdf5_restart.cc COMPONENTS base fluid MPI 2 ARGS ${CMAKE_CURRENT_SOURCE_DIR}/restart_new_dt.prm)
# Checkpoints portable across rank counts: 6 steps + checkpoint on 1 (2)
# ranks continued on 2 (1) to 12 equal 12 steps on 1 and on 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fluid_restart_ranks_write SOURCE restart_ranks.cc COMPONENTS base fluid MPI ${_np}
    PROGRAM fluid_restart_ranks ARGS ${CMAKE_SOURCE_DIR}/prm/dfg_2d2.prm ${CMAKE_CURRENT_BINARY_DIR}/fluid_restart_ranks_shared write)
  set_tests_properties(fluid_restart_ranks_write.mpirun${_np} PROPERTIES
    FIXTURES_SETUP fluid_checkpoint_${_np}_ranks)
endforeach()
foreach(_np 1 2)
  ifem_add_test(NAME fluid_restart_ranks SOURCE restart_ranks.cc COMPONENTS base fluid MPI ${_np}
    PROGRAM fluid_restart_ranks ARGS ${CMAKE_SOURCE_DIR}/prm/dfg_2d2.prm ${CMAKE_CURRENT_BINARY_DIR}/fluid_restart_ranks_shared continue)
  set_tests_properties(fluid_restart_ranks.mpirun${_np} PROPERTIES
    FIXTURES_REQUIRED "fluid_checkpoint_1_ranks;fluid_checkpoint_2_ranks")
endforeach()
# The DFG 3D channel generator (Grid generator = dfg_3d_channel).
ifem_add_test(NAME fluid_dfg_3d_mesh SOURCE dfg_3d_mesh.cc COMPONENTS base)
# boundary-condition tests (doc/fluid.md, "Boundary conditions: how they
# are verified"): slip, periodic, traction/pressure, do-nothing, AMR.
ifem_add_test(NAME fluid_bc_slip SOURCE bc_slip.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_bc_slip SOURCE bc_slip.cc COMPONENTS base fluid MPI 2 ARGS short)
ifem_add_test(NAME fluid_bc_periodic SOURCE bc_periodic.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_bc_periodic SOURCE bc_periodic.cc COMPONENTS base fluid MPI 2 ARGS short)
ifem_add_test(NAME fluid_bc_pressure SOURCE bc_pressure.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_bc_amr SOURCE bc_amr.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_bc_amr SOURCE bc_amr.cc COMPONENTS base fluid MPI 2)
# The same through build/ifem and the .prm entries: line probes through
# vertices against the exact nodal values (the .output files are analytic).
ifem_add_prm_test(NAME fluid_bc_periodic_channel PRM ${CMAKE_CURRENT_SOURCE_DIR}/bc_periodic_channel.prm
  RESULT output-bc-periodic/vertical.csv EXPECTED ${CMAKE_CURRENT_SOURCE_DIR}/bc_periodic_channel.output
  NUMDIFF_REL 1e-12 NUMDIFF_ABS 1e-10)
ifem_add_prm_test(NAME fluid_bc_periodic_channel.mpirun2 PRM ${CMAKE_CURRENT_SOURCE_DIR}/bc_periodic_channel.prm MPI 2
  RESULT output-bc-periodic/vertical.csv EXPECTED ${CMAKE_CURRENT_SOURCE_DIR}/bc_periodic_channel.output
  NUMDIFF_REL 1e-12 NUMDIFF_ABS 1e-10)
ifem_add_prm_test(NAME fluid_bc_slip_channel PRM ${CMAKE_CURRENT_SOURCE_DIR}/bc_slip_channel.prm
  RESULT output-bc-slip/vertical.csv EXPECTED ${CMAKE_CURRENT_SOURCE_DIR}/bc_slip_channel.output
  NUMDIFF_REL 1e-12 NUMDIFF_ABS 1e-10)
# NavierStokes::set_coupling_term (a non-local term on far-apart DoF groups,
# for the implicit IFEM coupling): Jacobian = FD, quadratic Newton, 1 = 2
# ranks (the same .output).
ifem_add_test(NAME fluid_coupling_term SOURCE coupling_term.cc COMPONENTS base fluid NUMDIFF_REL 1e-7)
ifem_add_test(NAME fluid_coupling_term SOURCE coupling_term.cc COMPONENTS base fluid MPI 2 NUMDIFF_REL 1e-7)
# Stabilization/Force in strong residual: a nodal force balanced by a
# pressure gives u = 0 exactly with it, a spurious flow without.
ifem_add_test(NAME fluid_force_residual SOURCE force_residual.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_force_residual SOURCE force_residual.cc COMPONENTS base fluid MPI 2)
# NavierStokes::resolve(): a step solved again with another force equals the
# step taken with it; a failed solve restores the state before the step.
ifem_add_test(NAME fluid_resolve SOURCE resolve.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_resolve SOURCE resolve.cc COMPONENTS base fluid MPI 2)
# Linear solver/Preconditioner = block: the same solution as the direct
# solver (1 and 2 ranks), and FGMRES iterations per Newton step that grow
# by at most 1.3x per refinement over 32^2, 64^2, 128^2 (cavity Re 100,
# steady and three BDF2 steps), and (BDF2) by at most 2x over dt = 0.001 -
# 0.1 (doc/fluid.md, "Block preconditioner").
ifem_add_test(NAME fluid_block_preconditioner SOURCE block_preconditioner.cc COMPONENTS base fluid ARGS solution)
ifem_add_test(NAME fluid_block_preconditioner SOURCE block_preconditioner.cc COMPONENTS base fluid MPI 2 ARGS solution)
ifem_add_test(NAME fluid_block_preconditioner_iterations SOURCE block_preconditioner.cc PROGRAM fluid_block_preconditioner COMPONENTS base fluid ARGS iterations steady)
ifem_add_test(NAME fluid_block_preconditioner_iterations_bdf2 SOURCE block_preconditioner.cc PROGRAM fluid_block_preconditioner COMPONENTS base fluid ARGS iterations bdf2)
# Linear solver/Preconditioner = pcd (the pressure convection-diffusion
# Schur approximation): the same solution as the direct solver (1 and 2
# ranks) on the cavity, steady and BDF2, and on DFG 2D-2's channel at level
# 1 with a refined ring (hanging nodes, the inflow's Dirichlet pressure in
# A_p), three BDF2 steps; and on the cavity the iteration criteria of
# `block` (1.3x per refinement, 2x over dt). On DFG 2D-2 its counts are not
# h-robust (doc/benchmarks.md, "Fluid preconditioners"), so no DFG
# iteration test.
ifem_add_test(NAME fluid_block_preconditioner_pcd SOURCE block_preconditioner.cc PROGRAM fluid_block_preconditioner COMPONENTS base fluid ARGS solution pcd)
ifem_add_test(NAME fluid_block_preconditioner_pcd SOURCE block_preconditioner.cc PROGRAM fluid_block_preconditioner COMPONENTS base fluid MPI 2 ARGS solution pcd)
ifem_add_test(NAME fluid_block_preconditioner_pcd_iterations SOURCE block_preconditioner.cc PROGRAM fluid_block_preconditioner COMPONENTS base fluid ARGS iterations steady pcd)
ifem_add_test(NAME fluid_block_preconditioner_pcd_iterations_bdf2 SOURCE block_preconditioner.cc PROGRAM fluid_block_preconditioner COMPONENTS base fluid ARGS iterations bdf2 pcd)
# Linear solver/Preconditioner = simple (SIMPLE's Schur approximation C -
# B' diag(A)^-1 B from the Jacobian's own blocks): the cavity (steady,
# BDF2) and DFG 2D-2's channel give the direct solver's solution, 1 and 2
# ranks. Its iteration counts are a measurement (doc/benchmarks.md): it is
# not robust in h in the steady viscous limit.
ifem_add_test(NAME fluid_block_preconditioner_simple SOURCE block_preconditioner.cc PROGRAM fluid_block_preconditioner COMPONENTS base fluid ARGS solution simple)
ifem_add_test(NAME fluid_block_preconditioner_simple SOURCE block_preconditioner.cc PROGRAM fluid_block_preconditioner COMPONENTS base fluid MPI 2 ARGS solution simple)
# With the velocity-first numbering deal.II 9.4's DataOut hangs on two
# ranks; the fluid writes its fields through a copy in the standard
# numbering (copy_to_numbering: exact on a mesh with hanging nodes, 2d and
# 3d, 1 and 2 ranks), and a block-preconditioned run on two ranks writes
# its fields (vtu and hdf5) within the timeout.
ifem_add_test(NAME fluid_output_numbering SOURCE output_numbering.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_output_numbering SOURCE output_numbering.cc COMPONENTS base fluid MPI 2)
foreach(_format vtu hdf5)
  ifem_add_prm_test(NAME fluid_block_output_two_ranks_${_format} PRM ${CMAKE_SOURCE_DIR}/prm/cavity_re100.prm MPI 2
    TIMEOUT 120
    ARGS --set "Mesh/Global refinements=3" --set "Linear solver/Method=gmres"
      --set "Linear solver/Preconditioner=block" --set "Output/Output format=${_format}")
endforeach()
# The random stress of `Brownian motion` (doc/brownian.md): its covariance
# against the fluctuation-dissipation closed form (4 standard errors); a
# periodic box on 1 and 2 ranks against one stored output, restart, and
# Temperature 0 bitwise off; bad input.
ifem_add_test(NAME fluid_brownian_statistics SOURCE brownian.cc COMPONENTS base fluid
  PROGRAM fluid_brownian ARGS statistics)
ifem_add_test(NAME fluid_brownian_run SOURCE brownian.cc COMPONENTS base fluid
  PROGRAM fluid_brownian ARGS run NUMDIFF_REL 1e-10)
ifem_add_test(NAME fluid_brownian_run SOURCE brownian.cc COMPONENTS base fluid
  PROGRAM fluid_brownian MPI 2 ARGS run NUMDIFF_REL 1e-10)
ifem_add_test(NAME fluid_brownian_bad_input SOURCE brownian.cc COMPONENTS base fluid
  PROGRAM fluid_brownian ARGS bad_input)
# The fluid's assembly per cell, residual alone and with the Jacobian, 2d
# (128 x 128) and 3d (32^3) (doc/benchmarks.md, "Fluid assembly"; a
# measurement: it checks only that both give the same residual).
ifem_add_test(NAME fluid_assembly_cost SOURCE assembly_cost.cc COMPONENTS base fluid LABELS benchmark)
