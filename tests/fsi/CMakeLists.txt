## Tests of the fsi component (the IFEM driver)
# Passive tracer: uniform flow and rigid rotation, two solids; 1 and 2 ranks.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_passive_tracer SOURCE passive_tracer.cc
    COMPONENTS fsi MPI ${_np})
endforeach()
# Momentum of fluid + solid in a periodic box: zero while a deformed disc
# relaxes, (rho_s - rho_f) V0 g t under gravity.
ifem_add_test(NAME fsi_momentum SOURCE momentum.cc COMPONENTS fsi)
# The disc-in-cavity scene, coarse, 20 steps: regression against the stored
# output; 1 and 2 ranks compare with the same file.
foreach(_np 1 2)
  ifem_add_test(NAME fsi_disc_cavity SOURCE disc_cavity.cc COMPONENTS fsi
    MPI ${_np} ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
    NUMDIFF_REL 1e-6 NUMDIFF_ABS 1e-9)
endforeach()
