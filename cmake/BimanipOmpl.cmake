# OMPL 1.5 from Debian (libompl-dev): its config file has no imported target (and names Boost
# libraries that are not installed), so one is made from its variables. Included by
# src/planning/ and by the installed package's config.
if(NOT TARGET bimanip_ompl)
  find_package(ompl REQUIRED)
  # OMPL_LIBRARIES also names Boost's libraries (development files not installed, and not needed:
  # libompl.so carries its own runtime dependencies), so only libompl is linked.
  find_library(BIMANIP_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
  add_library(bimanip_ompl INTERFACE IMPORTED GLOBAL)
  target_include_directories(bimanip_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(bimanip_ompl INTERFACE ${BIMANIP_OMPL_LIBRARY})
endif()
