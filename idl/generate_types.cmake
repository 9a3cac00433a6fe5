# Runs fastddsgen once over every IDL file into a scratch folder, then copies each
# file's own outputs into OUT_DIR/<pkg>/<msg|srv|action>/ so the generated #include
# "pkg/msg/X.h" paths resolve. fastddsgen also regenerates every *included* type
# next to the including one; copying only a file's own outputs keeps exactly one
# definition of each type.
#   -DIDL_DIR=  folder holding pkg/msg/X.idl     -DOUT_DIR=  generated tree
#   -DSCRATCH=  scratch folder                    -DIDL_FILES= ;-list of pkg/kind/X.idl
file(REMOVE_RECURSE "${SCRATCH}" "${SCRATCH}.tmp")
file(MAKE_DIRECTORY "${SCRATCH}" "${SCRATCH}.tmp")
set(abs_files "")
foreach(rel IN LISTS IDL_FILES)
  list(APPEND abs_files "${IDL_DIR}/${rel}")
endforeach()
execute_process(
  # A temporary folder of this build's own: fastddsgen's default (/tmp) is shared, and two
  # builds generating at once wrote each other's include paths into the headers.
  COMMAND fastddsgen -typeros2 -cs -replace -t "${SCRATCH}.tmp" -I "${IDL_DIR}" -d "${SCRATCH}" ${abs_files}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# fastddsgen 2.3 reports some parse errors only as a Java exception with exit 0.
if(NOT rc EQUAL 0 OR err MATCHES "Exception|ERROR" OR out MATCHES "Exception|ERROR")
  message(FATAL_ERROR "fastddsgen failed (${rc}):\n${out}\n${err}")
endif()
foreach(rel IN LISTS IDL_FILES)
  get_filename_component(dir "${rel}" DIRECTORY)
  get_filename_component(name "${rel}" NAME_WE)
  file(MAKE_DIRECTORY "${OUT_DIR}/${dir}")
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    if(NOT EXISTS "${SCRATCH}/${name}${suffix}")
      message(FATAL_ERROR "fastddsgen did not produce ${name}${suffix} for ${rel}")
    endif()
    file(COPY_FILE "${SCRATCH}/${name}${suffix}" "${OUT_DIR}/${dir}/${name}${suffix}"
         ONLY_IF_DIFFERENT)
  endforeach()
endforeach()
