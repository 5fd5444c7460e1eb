#include "viz/base/pvd_reader.hpp"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "io/input_error.hpp"
#include "viz/base/vtk_errors.hpp"

namespace imrad {
namespace {

double parse_time(const char* text, const std::string& where) {
  if (text == nullptr) return 0.0;  // ParaView treats a missing timestep as 0
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE) {
    throw InputError(where + ": timestep \"" + text + "\" is not a number");
  }
  return value;
}

}  // namespace

std::vector<PvdStep> read_pvd(const std::filesystem::path& pvd_path) {
  const std::string name = pvd_path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(pvd_path, ec)) {
    throw InputError(name + ": no such file (expected a .pvd time series)");
  }
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(name.c_str());
  {
    viz::CapturedVtkOutput quiet;  // syntax errors become the one line below
    if (parser->Parse() == 0 || parser->GetRootElement() == nullptr) {
      throw InputError(name + ": not a well-formed XML file (expected a .pvd time series)");
    }
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  const char* type = root->GetAttribute("type");
  if (std::strcmp(root->GetName(), "VTKFile") != 0 || type == nullptr ||
      std::strcmp(type, "Collection") != 0) {
    throw InputError(name + ": expected <VTKFile type=\"Collection\">");
  }
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (collection == nullptr) throw InputError(name + ": no <Collection> element");

  std::vector<PvdStep> steps;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* data_set = collection->GetNestedElement(i);
    if (std::strcmp(data_set->GetName(), "DataSet") != 0) continue;
    const std::string where = name + ": DataSet " + std::to_string(steps.size());
    const char* file = data_set->GetAttribute("file");
    if (file == nullptr || *file == '\0') throw InputError(where + " has no file attribute");
    steps.push_back({parse_time(data_set->GetAttribute("timestep"), where), file});
  }
  return steps;
}

}  // namespace imrad
