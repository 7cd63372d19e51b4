ifem_add_test(NAME base_statistics SOURCE statistics.cc COMPONENTS base)
ifem_add_test(NAME base_parameters SOURCE parameters.cc COMPONENTS base)
