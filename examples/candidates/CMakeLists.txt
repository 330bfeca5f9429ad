# The C example candidate: one file, no dependency but libm.
add_executable(closed_form_c closed_form.c)
set_target_properties(closed_form_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(closed_form_c PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(closed_form_c PRIVATE m)
