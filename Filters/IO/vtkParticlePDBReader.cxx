#include "vtkParticlePDBReader.h"

#include "ParticleAOAtomArrays.h"
#include "ParticleAOElementRadii.h"
#include "ParticleAOLineReader.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

using particleao::LineReader;

vtkStandardNewMacro(vtkParticlePDBReader);

vtkParticlePDBReader::vtkParticlePDBReader() = default;

vtkParticlePDBReader::~vtkParticlePDBReader() = default;

namespace
{
std::string Upper(std::string_view text)
{
  std::string s(LineReader::Trim(text));
  for (auto& c : s)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return s;
}

int LenientInteger(std::string_view token)
{
  long long value = 0;
  return LineReader::ParseInteger(token, value) && value >= VTK_INT_MIN && value <= VTK_INT_MAX
    ? static_cast<int>(value)
    : -1; // not a decimal number (hybrid-36), or one an int cannot hold
}

double LenientDouble(std::string_view token)
{
  double value = 0.0;
  return LineReader::ParseDouble(token, value) ? value : 0.0;
}
}

namespace
{
const std::size_t CellColumns[6][2] = { { 7, 15 }, { 16, 24 }, { 25, 33 }, { 34, 40 }, { 41, 47 },
  { 48, 54 } };

std::vector<double> CellOf(const LineReader& reader)
{
  std::vector<double> cell;
  for (const auto& c : CellColumns)
  {
    cell.push_back(LenientDouble(reader.Columns(c[0], c[1])));
  }
  return cell;
}
}

bool vtkParticlePDBReader::ScanFrames(LineReader& reader)
{
  // One frame per MODEL record; none (or one) is a single frame from the start of the file.
  this->HeaderCell.clear();
  std::vector<Frame> models;
  std::vector<std::string_view> tokens;
  while (reader.Next())
  {
    std::string record;
    if (this->PQR)
    {
      LineReader::Split(reader.Line(), tokens);
      record = tokens.empty() ? std::string() : Upper(tokens[0]);
    }
    else
    {
      record = Upper(reader.Columns(1, 6));
    }
    if (record == "END")
    {
      break;
    }
    if (record == "CRYST1" && !this->PQR && models.empty())
    {
      this->HeaderCell = CellOf(reader);
    }
    if (record == "MODEL")
    {
      Frame frame;
      frame.Offset = reader.Where().Offset;
      frame.Line = reader.LineNumber();
      frame.Time = static_cast<double>(models.size());
      models.push_back(frame);
    }
  }
  if (models.size() < 2)
  {
    this->AddFrame(Frame());
    return false;
  }
  for (const Frame& frame : models)
  {
    this->AddFrame(frame);
  }
  return true;
}

void vtkParticlePDBReader::ReadFrame(LineReader& reader, const Frame& frame, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  particleao::AtomArrays atoms;
  vtkNew<vtkDoubleArray> charge;
  charge->SetName("charge");

  std::vector<std::string_view> tokens;
  bool inModel = false;
  std::vector<double> cellValues = this->HeaderCell; // a later CRYST1 replaces it
  while (reader.Next())
  {
    const std::string& line = reader.Line();
    // PDB: the record name is columns 1-6. PQR: the first field (a serial can be glued to
    // HETATM when it has 5 digits, as in PDB).
    std::string record = Upper(reader.Columns(1, 6));
    std::string_view glued;
    if (this->PQR)
    {
      LineReader::Split(line, tokens);
      record = tokens.empty() ? std::string() : Upper(tokens[0]);
      if (record.size() > 6 && record.compare(0, 6, "HETATM") == 0)
      {
        glued = tokens[0].substr(6);
        record = "HETATM";
      }
    }
    if (record == "END" || record == "ENDMDL")
    {
      break; // the first model (or the whole file) is done
    }
    if (record == "MODEL")
    {
      if (inModel)
      {
        break; // a second MODEL without ENDMDL
      }
      inModel = true;
      continue;
    }
    if (record == "CRYST1" && !this->PQR)
    {
      cellValues = CellOf(reader);
      continue;
    }
    if (record != "ATOM" && record != "HETATM")
    {
      continue;
    }

    double x[3];
    double r = 0.0;
    int serial = -1;
    int resSeq = -1;
    char chainId = ' ';
    std::string name;
    std::string resName;
    int z = 0;
    if (this->PQR)
    {
      // PQR: "ATOM serial name resName [chainID] resSeq x y z charge radius", any spacing.
      if (glued.empty())
      {
        tokens.erase(tokens.begin()); // the record name
      }
      else
      {
        tokens[0] = glued; // the serial
      }
      const std::size_t n = tokens.size();
      if (n != 9 && n != 10)
      {
        reader.Fail("found " + std::to_string(n) + " fields after " + record +
          "; expected 9 or 10 (serial name resName [chainID] resSeq x y z charge radius)");
      }
      const char* axes[3] = { "x", "y", "z" };
      for (int k = 0; k < 3; ++k)
      {
        x[k] = reader.ToDouble(tokens[n - 5 + k], [&] {
          return std::string("the ") + axes[k] + " coordinate (field " +
            std::to_string(n - 4 + k) + " of " + std::to_string(n) + " after " + record + ")";
        });
      }
      charge->InsertNextValue(
        reader.ToDouble(tokens[n - 2], "the charge (the next-to-last field)"));
      r = reader.ToDouble(tokens[n - 1], "the radius in Å (the last field)");
      if (r < 0.0)
      {
        reader.Fail("negative radius " + LineReader::Excerpt(tokens[n - 1]) +
          "; expected a radius >= 0 in the last field");
      }
      serial = LenientInteger(tokens[0]);
      name = tokens[1];
      resName = tokens[2];
      chainId = n == 10 ? tokens[3][0] : ' ';
      resSeq = LenientInteger(tokens[n - 6]);
      z = particleao::ElementFromAtomName(name, resName);
    }
    else
    {
      if (line.size() < 54)
      {
        reader.Fail("the " + record + " record has " + std::to_string(line.size()) +
          " characters; expected at least 54 (x, y, z in columns 31-54)");
      }
      const char* what[3] = { "the x coordinate in columns 31-38 (PDB: real(8.3), Å)",
        "the y coordinate in columns 39-46 (PDB: real(8.3), Å)",
        "the z coordinate in columns 47-54 (PDB: real(8.3), Å)" };
      for (int k = 0; k < 3; ++k)
      {
        x[k] = reader.ToDouble(reader.Columns(31 + 8 * k, 38 + 8 * k), what[k]);
      }
      serial = LenientInteger(reader.Columns(7, 11));
      const std::string_view nameField = reader.Columns(13, 16);
      name = LineReader::Trim(nameField);
      resName = LineReader::Trim(reader.Columns(18, 21));
      chainId = line.size() >= 22 ? line[21] : ' ';
      resSeq = LenientInteger(reader.Columns(23, 26));
      atoms.Occupancy->InsertNextValue(LenientDouble(reader.Columns(55, 60)));
      atoms.BFactor->InsertNextValue(LenientDouble(reader.Columns(61, 66)));
      const std::string_view symbol = LineReader::Trim(reader.Columns(77, 78));
      z = symbol.empty() ? particleao::ElementFromPDBAtomName(nameField, resName)
                         : particleao::ElementFromSymbol(symbol);
      r = particleao::VdWRadius(z);
    }
    points->InsertNextPoint(x);
    atoms.Radius->InsertNextValue(r);
    atoms.Element->InsertNextValue(z);
    atoms.Id->InsertNextValue(serial);
    atoms.Residue->InsertNextValue(resSeq);
    atoms.Chain->InsertNextValue(static_cast<unsigned char>(chainId));
    atoms.HetAtm->InsertNextValue(record == "HETATM" ? 1 : 0);
    atoms.AtomName->InsertNextValue(name);
    atoms.ResidueName->InsertNextValue(resName);
  }

  if (points->GetNumberOfPoints() == 0)
  {
    const std::string model = frame.Offset == 0 && frame.Line == 1
      ? std::string(" in the first MODEL")
      : " in MODEL " + std::to_string(static_cast<long long>(frame.Time) + 1) + " (line " +
        std::to_string(frame.Line) + ")";
    reader.Fail(std::string("no ATOM or HETATM record") + (inModel ? model : "") +
      "; expected a " + (this->PQR ? "PQR" : "PDB") + " file with at least one atom");
  }
  if (!cellValues.empty())
  {
    vtkNew<vtkDoubleArray> cell;
    cell->SetName("cell");
    for (double v : cellValues)
    {
      cell->InsertNextValue(v);
    }
    output->GetFieldData()->AddArray(cell);
  }
  output->SetPoints(points);
  auto* pd = output->GetPointData();
  atoms.AddTo(pd, !this->PQR);
  if (this->PQR)
  {
    pd->AddArray(charge);
  }
}

void vtkParticlePDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Format: " << (this->PQR ? "PQR" : "PDB") << "\n";
}
