# junction_add_part(<part> [FOLDER <dir>] [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# One library per architecture part, built from every src/*.cpp and src/*/*.cpp of its folder: junction_<part>,
# aliased junction::<part>, exported and installed with the headers of the folder's include/.
# FOLDER (relative to the calling CMakeLists.txt, default its own folder) holds a sub-library
# beside its parent, e.g. framework/study with headers under include/junction/framework/study/.
function(junction_add_part part)
  cmake_parse_arguments(ARG "" "FOLDER" "PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(folder ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARG_FOLDER)
    set(folder ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_FOLDER})
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/src/*.cpp ${folder}/src/*/*.cpp)
  add_library(junction_${part} ${sources})
  add_library(junction::${part} ALIAS junction_${part})
  set_target_properties(junction_${part} PROPERTIES EXPORT_NAME ${part} OUTPUT_NAME junction_${part}
                                                    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                                    UNITY_BUILD ${JUNCTION_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE ${JUNCTION_UNITY_BATCH})
  target_include_directories(junction_${part} PUBLIC $<BUILD_INTERFACE:${folder}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(junction_${part} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE junction_warnings ${ARG_PRIVATE_LIBS})
  install(TARGETS junction_${part} EXPORT junctionTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${folder}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
