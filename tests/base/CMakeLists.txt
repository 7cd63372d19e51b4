ifem_add_test(NAME base_statistics SOURCE statistics.cc COMPONENTS base)
ifem_add_test(NAME base_parameters SOURCE parameters.cc COMPONENTS base)
# The hdf5 output: one .h5 per step and its .xdmf, node coordinates and
# values against the closed form to 1e-12, a continued series (restart);
# 1 and 2 ranks.
ifem_add_test(NAME base_hdf5_output SOURCE hdf5_output.cc COMPONENTS base)
ifem_add_test(NAME base_hdf5_output SOURCE hdf5_output.cc COMPONENTS base MPI 2)
