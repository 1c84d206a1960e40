# Finds the VTK that Debian's ParaView ships (paraview-dev: headers in include/paraview-X.Y,
# libraries libvtk<Module>-pvX.Y.so). Debian's own libvtk9-dev cannot be installed beside
# python3-paraview (its python3-vtk9 conflicts), and ParaView's full CMake package pulls in
# Qt's development files, so only the modules vdem writes and reads with are imported here.
# Defines ParaViewVTK::IO (an interface target) and ParaViewVTK_FOUND.
set(_pv_versions 5.13 5.12 5.11 5.10)
foreach(_v IN LISTS _pv_versions)
  find_path(ParaViewVTK_INCLUDE_DIR vtkXMLPolyDataWriter.h PATH_SUFFIXES paraview-${_v})
  if(ParaViewVTK_INCLUDE_DIR)
    set(ParaViewVTK_VERSION ${_v})
    break()
  endif()
endforeach()

set(_pv_modules IOXML IOXMLParser IOCore CommonExecutionModel CommonDataModel CommonCore sys)
set(ParaViewVTK_LIBRARIES)
foreach(_m IN LISTS _pv_modules)
  find_library(ParaViewVTK_${_m}_LIBRARY NAMES vtk${_m}-pv${ParaViewVTK_VERSION})
  list(APPEND ParaViewVTK_LIBRARIES ${ParaViewVTK_${_m}_LIBRARY})
  list(APPEND _pv_required ParaViewVTK_${_m}_LIBRARY)
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(ParaViewVTK
  REQUIRED_VARS ParaViewVTK_INCLUDE_DIR ${_pv_required}
  VERSION_VAR ParaViewVTK_VERSION
  REASON_FAILURE_MESSAGE "install Debian's paraview-dev (tools/install-deps.sh does)")

if(ParaViewVTK_FOUND AND NOT TARGET ParaViewVTK::IO)
  add_library(ParaViewVTK::IO INTERFACE IMPORTED)
  # SYSTEM: VTK's headers are not ours to keep clean under -Wpedantic.
  set_target_properties(ParaViewVTK::IO PROPERTIES
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${ParaViewVTK_INCLUDE_DIR}"
    INTERFACE_INCLUDE_DIRECTORIES "${ParaViewVTK_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${ParaViewVTK_LIBRARIES}")
endif()
