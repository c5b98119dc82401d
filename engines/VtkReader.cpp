#include "engines/VtkReader.hpp"
#include "core/Error.hpp"
#include "engines/VtkErrors.hpp"
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

namespace spall {
namespace {

void readArrays(vtkDataSetAttributes* attrs, std::map<std::string, std::vector<double>>& out,
                std::map<std::string, int>& components) {
  for (int a = 0; a < attrs->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = attrs->GetArray(a);
    if (!arr || !arr->GetName()) continue;
    const int nc = arr->GetNumberOfComponents();
    std::vector<double>& v = out[arr->GetName()];
    v.resize(static_cast<std::size_t>(arr->GetNumberOfTuples()) * nc);
    for (vtkIdType t = 0; t < arr->GetNumberOfTuples(); ++t)
      for (int c = 0; c < nc; ++c) v[t * nc + c] = arr->GetComponent(t, c);
    components[arr->GetName()] = nc;
  }
}

// The value of attribute `name` in tag text, or empty if absent.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto p = tag.find(key);
  if (p == std::string::npos) return {};
  const auto b = p + key.size();
  return tag.substr(b, tag.find('"', b) - b);
}

} // namespace

VtkFrame readVtpFrame(const std::string& path) {
  // vtkXMLPolyDataReader only prints errors, so check what it can tell us explicitly.
  if (!std::filesystem::is_regular_file(path)) throw ConfigError("no VTK file '" + path + "'");
  captureVtkErrors();
  takeVtkError();
  vtkNew<vtkXMLPolyDataReader> r;
  if (!r->CanReadFile(path.c_str())) throw ConfigError("'" + path + "' is not a .vtp file");
  r->SetFileName(path.c_str());
  r->Update();
  const std::string why = takeVtkError();
  if (r->GetErrorCode() != 0 || !why.empty())
    throw ConfigError("cannot read '" + path + "'" + (why.empty() ? "" : ": " + why));
  vtkPolyData* pd = r->GetOutput();
  VtkFrame f;
  f.points = static_cast<std::size_t>(pd->GetNumberOfPoints());
  f.lines = static_cast<std::size_t>(pd->GetNumberOfLines());
  f.verts = static_cast<std::size_t>(pd->GetNumberOfVerts());
  if (vtkCellArray* lines = pd->GetLines())
    for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c) {
      vtkIdType n = 0;
      const vtkIdType* ids = nullptr;
      lines->GetCellAtId(c, n, ids);
      f.lineEnds.insert(f.lineEnds.end(), ids, ids + n);
    }
  readArrays(pd->GetPointData(), f.pointArrays, f.components);
  readArrays(pd->GetCellData(), f.cellArrays, f.components);
  vtkFieldData* fd = pd->GetFieldData();
  vtkDataArray* t = fd ? fd->GetArray("time") : nullptr;
  vtkDataArray* s = fd ? fd->GetArray("step") : nullptr;
  f.time = t && t->GetNumberOfTuples() > 0 ? t->GetComponent(0, 0)
                                           : std::numeric_limits<double>::quiet_NaN();
  f.step = s && s->GetNumberOfTuples() > 0 ? static_cast<std::int64_t>(s->GetComponent(0, 0)) : -1;
  return f;
}

std::vector<std::pair<double, std::string>> readPvd(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // VTK 9.1 has no collection reader; the recorder writes one <DataSet .../> tag per frame.
  std::vector<std::pair<double, std::string>> out;
  for (auto p = text.find("<DataSet"); p != std::string::npos; p = text.find("<DataSet", p + 1)) {
    const std::string tag = text.substr(p, text.find('>', p) - p);
    const std::string ts = attribute(tag, "timestep"), file = attribute(tag, "file");
    if (ts.empty() || file.empty())
      throw ConfigError("'" + path + "': DataSet without timestep/file");
    char* end = nullptr;
    const double t = std::strtod(ts.c_str(), &end);
    if (*end != '\0') throw ConfigError("'" + path + "': timestep '" + ts + "' is not a number");
    out.emplace_back(t, file);
  }
  return out;
}

} // namespace spall
