#include "vtkParticleLAMMPSDumpReader.h"

#include "ParticleAOElementRadii.h"
#include "ParticleAOLineReader.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <string>
#include <vector>

using particleao::LineReader;

vtkStandardNewMacro(vtkParticleLAMMPSDumpReader);

vtkParticleLAMMPSDumpReader::vtkParticleLAMMPSDumpReader() = default;

vtkParticleLAMMPSDumpReader::~vtkParticleLAMMPSDumpReader() = default;

namespace
{
bool IsItem(std::string_view line, std::string_view item)
{
  return LineReader::StartsWith(LineReader::Trim(line), item);
}

std::string Shorten(std::string_view line)
{
  return LineReader::Excerpt(line);
}

std::string AtomLineExpected(std::size_t i, long long n, std::size_t countLine)
{
  return "atom line " + std::to_string(i + 1) + " of the " + std::to_string(n) +
    " that ITEM: NUMBER OF ATOMS at line " + std::to_string(countLine) + " announces";
}

// The value line after ITEM: TIMESTEP / ITEM: NUMBER OF ATOMS.
long long ItemValue(LineReader& reader, const char* item)
{
  const std::string expected = std::string("the value of ITEM: ") + item;
  reader.Expect(expected);
  return reader.ToInteger(LineReader::Trim(reader.Line()), expected);
}
}

bool vtkParticleLAMMPSDumpReader::ScanFrames(LineReader& reader)
{
  // Where each frame starts and its timestep; the atom lines are only counted here (a frame's
  // values are checked when it is read), which is what makes opening a long dump fast.
  std::vector<Frame> frames;
  while (reader.Next())
  {
    if (LineReader::IsBlank(reader.Line()))
    {
      continue;
    }
    if (!IsItem(reader.Line(), "ITEM: TIMESTEP"))
    {
      reader.Fail("found '" + Shorten(reader.Line()) +
        "'; expected 'ITEM: TIMESTEP', the start of a LAMMPS dump frame");
    }
    Frame frame;
    frame.Offset = reader.Where().Offset;
    frame.Line = reader.LineNumber();
    frame.Time = static_cast<double>(ItemValue(reader, "TIMESTEP"));
    long long n = -1;
    std::size_t countLine = 0;
    for (;;)
    {
      reader.Expect([&] {
        return "ITEM: NUMBER OF ATOMS, ITEM: BOX BOUNDS and ITEM: ATOMS of the frame at line " +
          std::to_string(frame.Line);
      });
      const std::string& line = reader.Line();
      if (IsItem(line, "ITEM: NUMBER OF ATOMS"))
      {
        n = ItemValue(reader, "NUMBER OF ATOMS");
        countLine = reader.LineNumber();
        if (n < 0)
        {
          reader.Fail("negative number of atoms; expected a count >= 0");
        }
      }
      else if (IsItem(line, "ITEM: ATOMS"))
      {
        if (n < 0)
        {
          reader.Fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS; expected the count first");
        }
        for (long long i = 0; i < n; ++i)
        {
          reader.Expect([&] { return AtomLineExpected(i, n, countLine); });
          if (IsItem(reader.Line(), "ITEM:"))
          {
            reader.Fail("found '" + Shorten(reader.Line()) +
              "' (the frame is truncated); expected " + AtomLineExpected(i, n, countLine));
          }
        }
        break;
      }
      else if (IsItem(line, "ITEM: TIMESTEP"))
      {
        reader.Fail("a new frame starts before the frame at line " + std::to_string(frame.Line) +
          " has its ITEM: ATOMS; expected ITEM: ATOMS");
      }
      // Other items (BOX BOUNDS, TIME, UNITS) and their value lines are checked on reading.
    }
    frames.push_back(frame);
  }
  if (frames.empty())
  {
    reader.Fail("no ITEM: TIMESTEP in the file; expected a LAMMPS dump");
  }
  bool increasing = true;
  for (std::size_t i = 1; i < frames.size() && increasing; ++i)
  {
    if (!(frames[i].Time > frames[i - 1].Time))
    {
      increasing = false;
      vtkWarningMacro(<< reader.FileName() << ":" << frames[i].Line << ": timestep "
                      << frames[i].Time << " does not increase; the frame index is used as time");
    }
  }
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    if (!increasing)
    {
      frames[i].Time = static_cast<double>(i);
    }
    this->AddFrame(frames[i]);
  }
  return true;
}

void vtkParticleLAMMPSDumpReader::ReadFrame(
  LineReader& reader, const Frame&, vtkPolyData* output)
{
  reader.Expect("ITEM: TIMESTEP");
  const long long timestep = ItemValue(reader, "TIMESTEP");
  long long n = -1;
  std::size_t countLine = 0;
  double bounds[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } }; // lo, hi, tilt per axis
  bool hasBox = false;
  bool triclinic = false;
  std::vector<std::string_view> tokens;
  std::vector<std::string> columns;
  std::size_t atomsLine = 0;
  for (;;)
  {
    reader.Expect("ITEM: ATOMS");
    const std::string line(LineReader::Trim(reader.Line()));
    if (IsItem(line, "ITEM: NUMBER OF ATOMS"))
    {
      n = ItemValue(reader, "NUMBER OF ATOMS");
      countLine = reader.LineNumber();
    }
    else if (IsItem(line, "ITEM: BOX BOUNDS"))
    {
      LineReader::Split(std::string_view(line).substr(16), tokens);
      triclinic = std::find(tokens.begin(), tokens.end(), "xy") != tokens.end();
      const bool general = std::find(tokens.begin(), tokens.end(), "abc") != tokens.end();
      const std::size_t want = general ? 4 : (triclinic ? 3 : 2);
      for (int axis = 0; axis < 3; ++axis)
      {
        const std::string what = "line " + std::to_string(axis + 1) +
          " of 3 of ITEM: BOX BOUNDS (" +
          (general ? "a vector and an origin component" : triclinic ? "lo hi tilt" : "lo hi") +
          ")";
        reader.Expect(what);
        LineReader::Split(reader.Line(), tokens);
        if (tokens.size() != want)
        {
          reader.Fail("found " + std::to_string(tokens.size()) + " values; expected " +
            std::to_string(want) + ", " + what);
        }
        for (std::size_t k = 0; k < want && k < 3; ++k)
        {
          bounds[axis][k] = reader.ToDouble(tokens[k], what);
        }
      }
      hasBox = !general;
    }
    else if (IsItem(line, "ITEM: ATOMS"))
    {
      LineReader::Split(std::string_view(line).substr(11), tokens);
      columns.assign(tokens.begin(), tokens.end());
      atomsLine = reader.LineNumber();
      break;
    }
    // Other items and their values are skipped.
  }
  if (n < 0)
  {
    reader.Fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS; expected the count first");
  }

  // Columns by name.
  auto column = [&](const char* name) -> int {
    auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  };
  const char* const sets[4][3] = { { "x", "y", "z" }, { "xu", "yu", "zu" }, { "xs", "ys", "zs" },
    { "xsu", "ysu", "zsu" } };
  int xyz[3] = { -1, -1, -1 };
  bool scaled = false;
  for (int s = 0; s < 4 && xyz[0] < 0; ++s)
  {
    const int c[3] = { column(sets[s][0]), column(sets[s][1]), column(sets[s][2]) };
    if (c[0] >= 0 && c[1] >= 0 && c[2] >= 0)
    {
      std::copy(c, c + 3, xyz);
      scaled = s >= 2;
    }
  }
  if (xyz[0] < 0)
  {
    reader.Fail("ITEM: ATOMS has no coordinate columns; expected x y z, xu yu zu, xs ys zs or "
                "xsu ysu zsu");
  }
  if (scaled && !hasBox)
  {
    reader.Fail("scaled coordinates without an orthogonal or restricted-triclinic ITEM: BOX "
                "BOUNDS before ITEM: ATOMS; expected the box to convert xs ys zs");
  }
  const int radiusColumn = column("radius");
  const int diameterColumn = column("diameter");
  const int idColumn = column("id");
  const int typeColumn = column("type");
  const int elementColumn = column("element");

  // Box: lo/hi of the parallelepiped from the bounding box and tilts (LAMMPS' dump convention).
  double lo[3], hi[3];
  const double xy = bounds[0][2], xz = bounds[1][2], yz = bounds[2][2];
  lo[0] = bounds[0][0] - std::min({ 0.0, xy, xz, xy + xz });
  hi[0] = bounds[0][1] - std::max({ 0.0, xy, xz, xy + xz });
  lo[1] = bounds[1][0] - std::min(0.0, yz);
  hi[1] = bounds[1][1] - std::max(0.0, yz);
  lo[2] = bounds[2][0];
  hi[2] = bounds[2][1];

  // Arrays are reserved for no more atoms than the rest of the file can hold at one line of
  // `columns` values (2 bytes each at least) per atom: the scan only counted the frame's lines,
  // so a count with a long ITEM: ATOMS line over short lines must not allocate columns x count
  // values before the first line fails.
  const vtkIdType reserve =
    static_cast<vtkIdType>(reader.ReserveFor(static_cast<std::size_t>(n), 2 * columns.size()));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->Allocate(reserve);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  radius->Allocate(reserve);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("id");
  vtkNew<vtkIntArray> types, elements;
  types->SetName("type");
  elements->SetName("element");
  // One double array per other column.
  std::vector<vtkSmartPointer<vtkDoubleArray>> extra(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c)
  {
    const int ci = static_cast<int>(c);
    if (ci != xyz[0] && ci != xyz[1] && ci != xyz[2] && ci != radiusColumn && ci != idColumn &&
      ci != typeColumn && ci != elementColumn && column(columns[c].c_str()) == ci)
    {
      extra[c] = vtkSmartPointer<vtkDoubleArray>::New();
      extra[c]->SetName(columns[c].c_str());
      extra[c]->Allocate(reserve);
    }
  }

  // Coordinates and other columns as doubles, id and type as integers (a double would not hold
  // every id, and converting an out-of-range double back is undefined).
  std::vector<double> values(columns.size());
  std::vector<long long> integers(columns.size());
  auto columnExpected = [&](std::size_t c, const char* kind) {
    return [&, c, kind] {
      return std::string(kind) + " in column " + std::to_string(c + 1) + " (" +
        LineReader::Excerpt(columns[c]) + ") of ITEM: ATOMS at line " + std::to_string(atomsLine);
    };
  };
  for (long long i = 0; i < n; ++i)
  {
    reader.Expect([&] { return AtomLineExpected(i, n, countLine); });
    LineReader::Split(reader.Line(), tokens);
    if (tokens.size() != columns.size())
    {
      // The column names, at most 12 of them (the message stays one line long).
      std::string names;
      for (std::size_t c = 0; c < columns.size() && c < 12; ++c)
      {
        names += " " + columns[c];
      }
      if (columns.size() > 12)
      {
        names += " ...";
      }
      reader.Fail("found " + std::to_string(tokens.size()) + " values; expected " +
        std::to_string(columns.size()) + ", one per column of ITEM: ATOMS at line " +
        std::to_string(atomsLine) + " (" + LineReader::Excerpt(names, 200) + ")");
    }
    for (std::size_t c = 0; c < columns.size(); ++c)
    {
      const int ci = static_cast<int>(c);
      if (ci == elementColumn)
      {
        elements->InsertNextValue(particleao::ElementFromSymbol(tokens[c]));
      }
      else if (ci == idColumn)
      {
        integers[c] = reader.ToInteger(tokens[c], columnExpected(c, "an integer"));
      }
      else if (ci == typeColumn)
      {
        integers[c] = reader.ToInt(tokens[c], columnExpected(c, "an integer"));
      }
      else
      {
        values[c] = reader.ToDouble(tokens[c], columnExpected(c, "a number"));
      }
    }
    double x[3] = { values[xyz[0]], values[xyz[1]], values[xyz[2]] };
    if (scaled)
    {
      const double s[3] = { x[0], x[1], x[2] };
      x[0] = lo[0] + s[0] * (hi[0] - lo[0]) + s[1] * xy + s[2] * xz;
      x[1] = lo[1] + s[1] * (hi[1] - lo[1]) + s[2] * yz;
      x[2] = lo[2] + s[2] * (hi[2] - lo[2]);
    }
    points->InsertNextPoint(x);
    double r = this->DefaultRadius;
    if (radiusColumn >= 0)
    {
      r = values[radiusColumn];
    }
    else if (diameterColumn >= 0)
    {
      r = 0.5 * values[diameterColumn];
    }
    if (r < 0.0)
    {
      reader.Fail("negative " + std::string(radiusColumn >= 0 ? "radius" : "diameter") +
        "; expected a value >= 0");
    }
    radius->InsertNextValue(r);
    if (idColumn >= 0)
    {
      ids->InsertNextValue(static_cast<vtkIdType>(integers[idColumn]));
    }
    if (typeColumn >= 0)
    {
      types->InsertNextValue(static_cast<int>(integers[typeColumn]));
    }
    for (std::size_t c = 0; c < columns.size(); ++c)
    {
      if (extra[c])
      {
        extra[c]->InsertNextValue(values[c]);
      }
    }
  }

  output->SetPoints(points);
  auto* pd = output->GetPointData();
  pd->AddArray(radius);
  if (idColumn >= 0)
  {
    pd->AddArray(ids);
  }
  if (typeColumn >= 0)
  {
    pd->AddArray(types);
  }
  if (elementColumn >= 0)
  {
    pd->AddArray(elements);
  }
  for (const auto& a : extra)
  {
    if (a)
    {
      pd->AddArray(a);
    }
  }
  vtkNew<vtkDoubleArray> step;
  step->SetName("timestep");
  step->InsertNextValue(static_cast<double>(timestep));
  output->GetFieldData()->AddArray(step);
  if (hasBox)
  {
    vtkNew<vtkDoubleArray> box;
    box->SetName("box");
    for (int axis = 0; axis < 3; ++axis)
    {
      box->InsertNextValue(lo[axis]);
      box->InsertNextValue(hi[axis]);
    }
    output->GetFieldData()->AddArray(box);
    if (triclinic)
    {
      vtkNew<vtkDoubleArray> tilt;
      tilt->SetName("box_tilt");
      tilt->InsertNextValue(xy);
      tilt->InsertNextValue(xz);
      tilt->InsertNextValue(yz);
      output->GetFieldData()->AddArray(tilt);
    }
  }
}

void vtkParticleLAMMPSDumpReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DefaultRadius: " << this->DefaultRadius << "\n";
}
