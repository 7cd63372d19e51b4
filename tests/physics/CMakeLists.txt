## Tests of the physics component (ifem::physics).
# The potential against closed forms (doc/electrokinetics.md).
ifem_add_test(NAME physics_potential_manufactured SOURCE potential_manufactured.cc COMPONENTS base physics)
