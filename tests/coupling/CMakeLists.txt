## Tests of the coupling component
ifem_add_test(NAME coupling_reproduction SOURCE reproduction.cc COMPONENTS coupling)
ifem_add_test(NAME coupling_interpolation SOURCE interpolation.cc COMPONENTS coupling)
ifem_add_test(NAME coupling_conservation SOURCE conservation.cc COMPONENTS coupling)
ifem_add_test(NAME coupling_errors SOURCE errors.cc COMPONENTS coupling)
ifem_add_test(NAME coupling_kernels SOURCE kernels.cc COMPONENTS coupling)
