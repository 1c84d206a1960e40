#pragma once
// What the tests that read vdem's VTK files back share, apart from test_helpers.hpp so that the
// other test files do not compile VTK's headers.
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

namespace vdem::test {

// The polydata of a .vtp file, read by VTK's XML reader.
inline vtkSmartPointer<vtkPolyData> read_vtp(const std::filesystem::path& file) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  vtkSmartPointer<vtkPolyData> out = r->GetOutput();
  return out;
}

} // namespace vdem::test
