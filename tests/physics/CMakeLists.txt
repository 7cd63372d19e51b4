## Tests of the physics component (ifem::physics).
# The potential against closed forms (doc/electrokinetics.md).
ifem_add_test(NAME physics_potential_manufactured SOURCE potential_manufactured.cc COMPONENTS base physics)
ifem_add_test(NAME physics_potential_capacitor SOURCE potential_capacitor.cc COMPONENTS base physics NUMDIFF_REL 1e-6)
ifem_add_test(NAME physics_potential_capacitor SOURCE potential_capacitor.cc COMPONENTS base physics MPI 2 NUMDIFF_REL 1e-6)
