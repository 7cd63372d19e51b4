# Monitors (drag/lift, dp, point and line probes) on analytic fields.
ifem_add_test(NAME fluid_monitors_poiseuille SOURCE monitors_poiseuille.cc COMPONENTS base fluid)
ifem_add_test(NAME fluid_monitors_poiseuille SOURCE monitors_poiseuille.cc COMPONENTS base fluid MPI 2)
