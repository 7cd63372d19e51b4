## Tests of the fluid component (ifem::fluid).
ifem_add_test(NAME fluid_tau SOURCE tau.cc COMPONENTS base fluid)
# Monitors (drag/lift, dp, point and line probes) on analytic fields.
ifem_add_test(NAME fluid_monitors_poiseuille SOURCE monitors_poiseuille.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_poiseuille SOURCE monitors_poiseuille.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_monitors_3d SOURCE monitors_3d.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_3d SOURCE monitors_3d.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_monitors_bad_input SOURCE monitors_bad_input.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_bad_input SOURCE monitors_bad_input.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_jacobian SOURCE jacobian.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_jacobian SOURCE jacobian.cc COMPONENTS base fluid MPI 2)
ifem_add_test(NAME fluid_monitors_cylinder SOURCE monitors_cylinder.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_cylinder SOURCE monitors_cylinder.cc COMPONENTS base fluid MPI 2)
