add_library(proctex_vm
  batch_executor.cpp
  evaluate_constant.cpp
  executable.cpp
  parameter_values.cpp
  scalar_executor.cpp
  texture_image.cpp
  detail/batch_kernels.cpp
  detail/loop_budget.cpp
  detail/noise_binding.cpp
  detail/register_analysis.cpp
  detail/shading_io.cpp)
add_library(proctex::vm ALIAS proctex_vm)
target_link_libraries(proctex_vm PUBLIC proctex::ir proctex::noise proctex::base proctex_options)

if(PROCTEX_BUILD_TESTS)
  proctex_add_test(NAME vm_test
    SOURCES vm_ops_test.cpp
      vm_exec_test.cpp
      vm_fields_test.cpp
      vm_noise_test.cpp
      vm_random_test.cpp
      texture_image_test.cpp
    LIBS proctex::vm)
endif()
