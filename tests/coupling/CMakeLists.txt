## Tests of the coupling component
ifem_add_test(NAME coupling_reproduction SOURCE reproduction.cc COMPONENTS coupling)
