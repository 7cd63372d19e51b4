## Tests of the physics component (ifem::physics).
# The potential against closed forms (doc/electrokinetics.md).
ifem_add_test(NAME physics_potential_manufactured SOURCE potential_manufactured.cc COMPONENTS base physics)
ifem_add_test(NAME physics_potential_capacitor SOURCE potential_capacitor.cc COMPONENTS base physics NUMDIFF_REL 1e-6)
ifem_add_test(NAME physics_potential_capacitor SOURCE potential_capacitor.cc COMPONENTS base physics MPI 2 NUMDIFF_REL 1e-6)
ifem_add_test(NAME physics_potential_ac_limit SOURCE potential_ac_limit.cc COMPONENTS base physics)
ifem_add_test(NAME physics_clausius_mossotti SOURCE clausius_mossotti.cc COMPONENTS base physics)
# Bad input names the entry (the electrode check is collective).
ifem_add_test(NAME physics_electric_field_bad_input SOURCE electric_field_bad_input.cc COMPONENTS base physics)
ifem_add_test(NAME physics_electric_field_bad_input SOURCE electric_field_bad_input.cc COMPONENTS base physics MPI 2)
# The surface pair potentials: -dPhi_h/dx by central differences, zero
# total force and torque, the flat-gap closed form, bad input
# (doc/physics.md).
ifem_add_test(NAME physics_surface_potentials SOURCE surface_potentials.cc COMPONENTS base solid physics)
# The electrokinetic force terms: electrophoresis in a uniform DC and AC
# field, dielectrophoresis on a small sphere in the 3d coaxial field, bad
# input (doc/electrokinetics.md).
ifem_add_test(NAME physics_electrokinetic_terms SOURCE electrokinetic_terms.cc COMPONENTS base solid physics)
# The electro-osmotic slip at the walls' DoFs: tangential part, corner
# average, DC and AC in time (doc/electrokinetics.md); 1 and 2 ranks.
ifem_add_test(NAME physics_electro_osmotic_slip SOURCE electro_osmotic_slip.cc COMPONENTS base physics)
ifem_add_test(NAME physics_electro_osmotic_slip SOURCE electro_osmotic_slip.cc COMPONENTS base physics MPI 2)
# The wall potential: -dPhi_h/dx by central differences, the distance
# from a circle's polygon against closed forms, bad input (doc/physics.md).
ifem_add_test(NAME physics_wall_potential SOURCE wall_potential.cc COMPONENTS base solid physics)
ifem_add_test(NAME physics_wall_potential SOURCE wall_potential.cc COMPONENTS base solid physics MPI 2)
# The volume penalty on hollow cells: -dPhi/dx by differences, a stretch's
# closed forms, refusals.
ifem_add_test(NAME physics_volume_constraint SOURCE volume_constraint.cc COMPONENTS base solid physics)
# The pair potentials through periodic boundaries: the same as inside the
# box at the same separation; a disc and its own images.
ifem_add_test(NAME physics_periodic_potentials SOURCE periodic_potentials.cc COMPONENTS base solid physics)
# Many solids: one tree over all surface points against the per-pair
# search and the sum of one-pair terms; the copies' group name in Pairs;
# two terms of one type by labels (doc/physics.md).
ifem_add_test(NAME physics_surface_potentials_many SOURCE surface_potentials_many.cc COMPONENTS base solid physics)
# The pair term's time per evaluation for 1, 10, 100, 1000 cells, one tree
# against per pair (doc/benchmarks.md; times decide nothing).
ifem_add_test(NAME physics_pair_search_benchmark SOURCE pair_search_benchmark.cc COMPONENTS base solid physics LABELS benchmark TIMEOUT 3600)
# The rod monitors of the nanotube assembly (order parameter, bridging and
# deposited rods), the electrode_box mesh and the electro-orientation
# torque (doc/electrokinetics.md, "The nanotube assembly").
ifem_add_test(NAME physics_rod_monitors SOURCE rod_monitors.cc COMPONENTS base solid physics)
ifem_add_test(NAME physics_rod_monitors SOURCE rod_monitors.cc COMPONENTS base solid physics MPI 2)
