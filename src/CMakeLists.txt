# Modules in dependency order (DESIGN.md section 2): a module only links modules listed before it.
foreach(module core io eval synth net features track graph factors place slam viz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
