## Tests of the coupling component
ifem_add_test(NAME coupling_reproduction SOURCE reproduction.cc COMPONENTS coupling)
ifem_add_test(NAME coupling_interpolation SOURCE interpolation.cc COMPONENTS coupling)
ifem_add_test(NAME coupling_conservation SOURCE conservation.cc COMPONENTS coupling)
ifem_add_test(NAME coupling_errors SOURCE errors.cc COMPONENTS coupling)
ifem_add_test(NAME coupling_kernels SOURCE kernels.cc COMPONENTS coupling)
# A kernel registered from outside the component.
ifem_add_test(NAME coupling_registry SOURCE registry.cc COMPONENTS coupling)
# 1, 2 and 3 ranks: each compares itself with a serial computation, and
# prints the values that numdiff compares with the stored serial output.
foreach(_np 1 2 3)
  ifem_add_test(NAME coupling_parallel SOURCE parallel.cc COMPONENTS coupling
    MPI ${_np} NUMDIFF_REL 1e-12 NUMDIFF_ABS 1e-12)
endforeach()
# Cost per point of reinit / interpolate / spread on the fluid solver's own
# mesh (1e5 and 8e5 velocity DoFs), next to one fluid Newton iteration.
foreach(_np 1 2)
  ifem_add_test(NAME coupling_benchmark SOURCE benchmark.cc
    COMPONENTS coupling fluid MPI ${_np} LABELS benchmark TIMEOUT 3600)
endforeach()
# On the fluid solver's own DoFHandler, solution and constraints.
ifem_add_test(NAME coupling_fluid SOURCE fluid.cc COMPONENTS coupling fluid)
# Kernel supports across periodic boundaries: reproduction, exact periodic
# fields, translation by periods, kept totals and adjointness; 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME coupling_periodic SOURCE periodic.cc COMPONENTS coupling
    MPI ${_np})
endforeach()
