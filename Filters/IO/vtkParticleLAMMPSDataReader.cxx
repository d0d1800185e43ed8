#include "vtkParticleLAMMPSDataReader.h"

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

#include <cctype>
#include <string>
#include <vector>

using particleao::LineReader;

vtkStandardNewMacro(vtkParticleLAMMPSDataReader);

vtkParticleLAMMPSDataReader::vtkParticleLAMMPSDataReader() = default;

vtkParticleLAMMPSDataReader::~vtkParticleLAMMPSDataReader() = default;

namespace
{
// The line without its "# comment", trimmed; the comment (trimmed) in `comment`.
std::string_view Content(const std::string& line, std::string_view* comment = nullptr)
{
  const std::size_t hash = line.find('#');
  if (comment)
  {
    *comment = hash == std::string::npos
      ? std::string_view()
      : LineReader::Trim(std::string_view(line).substr(hash + 1));
  }
  return LineReader::Trim(std::string_view(line).substr(0, hash));
}

// Section keywords ("Atoms", "Velocities", "Pair Coeffs") start with a letter; data lines and
// header lines with a number.
bool IsKeyword(std::string_view content)
{
  return !content.empty() && std::isalpha(static_cast<unsigned char>(content.front()));
}
}

void vtkParticleLAMMPSDataReader::ReadFrame(LineReader& reader, const Frame&, vtkPolyData* output)
{
  reader.Expect("the title line of a LAMMPS data file");

  // Header: counts and box, up to the first section keyword.
  long long atoms = -1;
  std::size_t atomsLine = 0;
  double box[6] = { 0, 0, 0, 0, 0, 0 };
  double tilt[3] = { 0, 0, 0 };
  bool hasTilt = false;
  std::vector<std::string_view> tokens;
  const char* const axes[3][2] = { { "xlo", "xhi" }, { "ylo", "yhi" }, { "zlo", "zhi" } };
  while (reader.Next())
  {
    const std::string_view content = Content(reader.Line());
    if (content.empty())
    {
      continue;
    }
    if (IsKeyword(content))
    {
      reader.Unread();
      break;
    }
    LineReader::Split(content, tokens);
    if (tokens.size() == 2 && tokens[1] == "atoms")
    {
      atoms = reader.ToInteger(tokens[0], "the number of atoms ('N atoms')");
      atomsLine = reader.LineNumber();
      if (atoms < 0)
      {
        reader.Fail("negative number of atoms; expected a count >= 0");
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      if (tokens.size() == 4 && tokens[2] == axes[a][0] && tokens[3] == axes[a][1])
      {
        const std::string what =
          std::string("the box bounds '") + axes[a][0] + " " + axes[a][1] + "'";
        box[2 * a] = reader.ToDouble(tokens[0], what);
        box[2 * a + 1] = reader.ToDouble(tokens[1], what);
      }
    }
    if (tokens.size() == 6 && tokens[3] == "xy" && tokens[4] == "xz" && tokens[5] == "yz")
    {
      for (int k = 0; k < 3; ++k)
      {
        tilt[k] = reader.ToDouble(tokens[k], "the tilt factors 'xy xz yz'");
      }
      hasTilt = true;
    }
    // Other header lines (N atom types, N bonds, ...) are not needed.
  }
  if (atoms < 0)
  {
    reader.Fail("no 'N atoms' line in the header; expected the number of atoms before the first "
                "section");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  // Reserve no more than the file can hold: the header's count is not checked against the Atoms
  // section yet ("10955161798 atoms" in a small file must fail at its end, not allocate 263 GB);
  // an atom line has at least 7 values, 14 bytes with their separators and line ending.
  points->Allocate(
    static_cast<vtkIdType>(reader.ReserveFor(static_cast<std::size_t>(atoms), 14)));
  vtkNew<vtkDoubleArray> radius, density;
  radius->SetName("radius");
  density->SetName("density");
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("id");
  vtkNew<vtkIntArray> types, image;
  types->SetName("type");
  image->SetName("image");
  image->SetNumberOfComponents(3);

  // Sections: read Atoms, skip the others.
  const std::string sphere = "id type diameter density x y z [ix iy iz]";
  bool found = false;
  while (reader.Next())
  {
    std::string_view comment;
    const std::string_view content = Content(reader.Line(), &comment);
    if (content.empty())
    {
      continue;
    }
    if (!IsKeyword(content))
    {
      reader.Fail(found ? "more lines in the Atoms section than the " + std::to_string(atoms) +
            " that line " + std::to_string(atomsLine) + " announces; expected a section keyword"
                        : "a data line outside any section; expected a section keyword");
    }
    if (content != "Atoms")
    {
      // Skip this section's lines, up to the next keyword.
      while (reader.Next())
      {
        if (IsKeyword(Content(reader.Line())))
        {
          reader.Unread();
          break;
        }
      }
      continue;
    }
    const std::string style(comment); // a copy: `comment` views the current line
    if (!style.empty() && style != "sphere")
    {
      reader.Fail("atom style '" + LineReader::Excerpt(style) +
        "' is not supported; expected 'Atoms # sphere' (" + sphere +
        "). Supported atom styles: sphere");
    }
    const std::size_t sectionLine = reader.LineNumber();
    for (long long i = 0; i < atoms; ++i)
    {
      std::string_view line;
      do
      {
        reader.Expect([&] {
          return "line " + std::to_string(i + 1) + " of the " + std::to_string(atoms) +
            " atoms of the Atoms section at line " + std::to_string(sectionLine);
        });
        line = Content(reader.Line());
      } while (line.empty());
      if (IsKeyword(line))
      {
        reader.Fail("the Atoms section at line " + std::to_string(sectionLine) + " ends after " +
          std::to_string(i) + " lines; expected " + std::to_string(atoms) + " (the count at line " +
          std::to_string(atomsLine) + ")");
      }
      LineReader::Split(line, tokens);
      if (tokens.size() != 7 && tokens.size() != 10)
      {
        reader.Fail("found " + std::to_string(tokens.size()) +
          " values; expected 7 or 10 (atom style sphere: " + sphere + ")" +
          (style.empty() ? "; the Atoms line names no style" : ""));
      }
      ids->InsertNextValue(
        static_cast<vtkIdType>(reader.ToInteger(tokens[0], "the atom id (column 1)")));
      types->InsertNextValue(reader.ToInt(tokens[1], "the atom type (column 2)"));
      const double diameter = reader.ToDouble(tokens[2], "the diameter (column 3)");
      if (diameter < 0.0)
      {
        reader.Fail("negative diameter; expected a diameter >= 0 in column 3");
      }
      radius->InsertNextValue(0.5 * diameter);
      density->InsertNextValue(reader.ToDouble(tokens[3], "the density (column 4)"));
      const double x[3] = { reader.ToDouble(tokens[4], "the x coordinate (column 5)"),
        reader.ToDouble(tokens[5], "the y coordinate (column 6)"),
        reader.ToDouble(tokens[6], "the z coordinate (column 7)") };
      points->InsertNextPoint(x);
      int flags[3] = { 0, 0, 0 };
      for (std::size_t k = 7; k < tokens.size(); ++k)
      {
        flags[k - 7] = reader.ToInt(tokens[k], "an image flag (columns 8-10)");
      }
      image->InsertNextTypedTuple(flags);
    }
    found = true;
  }
  if (!found && atoms > 0)
  {
    reader.Fail("the file ends without an Atoms section; expected 'Atoms # sphere' and " +
      std::to_string(atoms) + " lines (the count at line " + std::to_string(atomsLine) + ")");
  }

  output->SetPoints(points);
  auto* pd = output->GetPointData();
  pd->AddArray(radius);
  pd->AddArray(ids);
  pd->AddArray(types);
  pd->AddArray(density);
  pd->AddArray(image);
  vtkNew<vtkDoubleArray> boxArray;
  boxArray->SetName("box");
  for (double b : box)
  {
    boxArray->InsertNextValue(b);
  }
  output->GetFieldData()->AddArray(boxArray);
  if (hasTilt)
  {
    vtkNew<vtkDoubleArray> tiltArray;
    tiltArray->SetName("box_tilt");
    for (double t : tilt)
    {
      tiltArray->InsertNextValue(t);
    }
    output->GetFieldData()->AddArray(tiltArray);
  }
}

void vtkParticleLAMMPSDataReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
