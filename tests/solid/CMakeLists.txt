ifem_add_test(NAME solid_materials SOURCE materials.cc COMPONENTS solid)
