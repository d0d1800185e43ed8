// libFuzzer target for one ParticleAO particle reader (Utilities/fuzz.sh builds one executable
// per format from this file: PARTICLEAO_FUZZ_READER is the class, PARTICLEAO_FUZZ_EXTENSION the
// file extension).
//
// Each input is written to a temporary file and read by a new reader: UpdateInformation(),
// Update(), and for a time series also UpdateTimeStep() on the first, a middle and the last
// time step and on a time before the first. Bad input must give what vtkParticleFileReader
// promises: exactly one error per update, of the form "<file>:<line>: ..." and at most ~1000
// characters long (file content only in excerpts), an error code and an empty output. A good read must give one vertex cell per point and point data arrays of one
// tuple per point. Anything else aborts (a finding), as do crashes, leaks, UB (ASan, UBSan) and
// exceptions that escape the reader. The readers' error messages are caught by an observer and
// not printed; any other VTK message (from another object) is a finding too.
#include PARTICLEAO_FUZZ_HEADER

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
// Messages that reach the output window come from objects without an observer: not the reader.
class FuzzOutputWindow : public vtkOutputWindow
{
public:
  static FuzzOutputWindow* New();
  vtkTypeMacro(FuzzOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    std::fprintf(stderr, "fuzz: unexpected VTK message (not from the reader):\n%s\n", text);
    std::abort();
  }
};
vtkStandardNewMacro(FuzzOutputWindow);

struct Log
{
  std::vector<std::string> Errors;
  int Warnings = 0;
  int Executions = 0; // RequestData runs (StartEvent): an update of an unchanged request has none
};

void OnMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* log = static_cast<Log*>(clientData);
  if (event == vtkCommand::StartEvent)
  {
    ++log->Executions;
  }
  else if (event == vtkCommand::ErrorEvent)
  {
    log->Errors.emplace_back(callData ? static_cast<const char*>(callData) : "");
  }
  else
  {
    ++log->Warnings;
  }
}

[[noreturn]] void Finding(const std::string& what)
{
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

std::string& TempPath()
{
  static std::string path;
  return path;
}

// The contract of one update (see the top of this file).
void CheckUpdate(vtkParticleFileReader* reader, Log& log, const char* what)
{
  vtkPolyData* output = reader->GetOutput();
  const vtkIdType n = output->GetNumberOfPoints();
  static const bool verbose = std::getenv("PARTICLEAO_FUZZ_VERBOSE") != nullptr;
  if (verbose)
  {
    std::fprintf(stderr, "fuzz: %s: %d executions, error code %lu, %lld points, %s\n", what,
      log.Executions, reader->GetErrorCode(), static_cast<long long>(n),
      log.Errors.empty() ? "no error" : log.Errors[0].c_str());
  }
  if (log.Executions == 0 && log.Errors.empty())
  {
    return; // nothing ran: the output and error code are those of the previous update
  }
  if (log.Executions != 1)
  {
    Finding(std::string(what) + ": " + std::to_string(log.Executions) + " executions");
  }
  if (reader->GetErrorCode() != 0)
  {
    if (log.Errors.size() != 1)
    {
      Finding(std::string(what) + ": error code " + std::to_string(reader->GetErrorCode()) +
        " with " + std::to_string(log.Errors.size()) + " error messages; expected exactly 1");
    }
    // "<file>:<line>: <message>"
    const std::string where = TempPath() + ":";
    const std::size_t at = log.Errors[0].find(where);
    const std::size_t digits = at == std::string::npos ? at : at + where.size();
    if (at == std::string::npos || digits >= log.Errors[0].size() ||
      log.Errors[0][digits] < '1' || log.Errors[0][digits] > '9')
    {
      Finding(std::string(what) + ": the error does not name <file>:<line>: " + log.Errors[0]);
    }
    // A message quotes the file only in excerpts: one readable line whatever the input holds
    // (VTK's prefix "ERROR: In <source file>, line N\n<class> (<address>): " included).
    if (log.Errors[0].size() > 1000 + 2 * TempPath().size())
    {
      Finding(std::string(what) + ": an error message of " + std::to_string(log.Errors[0].size()) +
        " characters: " + log.Errors[0].substr(0, 300) + "...");
    }
    if (n != 0 || output->GetNumberOfCells() != 0)
    {
      Finding(std::string(what) + ": output not empty after an error");
    }
  }
  else
  {
    if (!log.Errors.empty())
    {
      Finding(std::string(what) + ": an error message without an error code: " + log.Errors[0]);
    }
    if (output->GetNumberOfVerts() != n || output->GetVerts()->GetNumberOfConnectivityIds() != n)
    {
      Finding(std::string(what) + ": " + std::to_string(n) + " points but " +
        std::to_string(output->GetNumberOfVerts()) + " vertex cells");
    }
    vtkPointData* pd = output->GetPointData();
    if (n > 0 && !pd->GetArray("radius"))
    {
      Finding(std::string(what) + ": no radius array");
    }
    for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* a = pd->GetAbstractArray(i);
      if (a->GetNumberOfTuples() != n)
      {
        Finding(std::string(what) + ": point data '" + (a->GetName() ? a->GetName() : "?") +
          "' has " + std::to_string(a->GetNumberOfTuples()) + " tuples for " +
          std::to_string(n) + " points");
      }
    }
  }
  log.Errors.clear();
  log.Executions = 0;
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkNew<FuzzOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  const char* dir = std::getenv("PARTICLEAO_FUZZ_TMPDIR");
  if (!dir || !*dir)
  {
    dir = std::getenv("TMPDIR");
  }
  TempPath() = std::string(dir && *dir ? dir : "/tmp") + "/particleao-fuzz-" +
    std::to_string(static_cast<long>(getpid())) + PARTICLEAO_FUZZ_EXTENSION;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string& path = TempPath();
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
    {
      Finding("cannot write " + path);
    }
    if (size > 0 && std::fwrite(data, 1, size, f) != size)
    {
      Finding("cannot write " + path);
    }
    std::fclose(f);
  }

  Log log;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(OnMessage);
  observer->SetClientData(&log);
  vtkNew<PARTICLEAO_FUZZ_READER> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->AddObserver(vtkCommand::WarningEvent, observer);
  reader->AddObserver(vtkCommand::StartEvent, observer);
  reader->SetFileName(path.c_str());

  reader->UpdateInformation();
  if (!log.Errors.empty())
  {
    Finding("an error from UpdateInformation (errors are reported by RequestData): " +
      log.Errors[0]);
  }
  log.Executions = 0;
  reader->Update();
  CheckUpdate(reader, log, "Update()");

  vtkInformation* info = reader->GetOutputInformation(0);
  vtkInformationDoubleVectorKey* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (info->Has(key))
  {
    const int count = info->Length(key);
    if (count < 1 || count != reader->GetNumberOfFrames())
    {
      Finding(std::to_string(count) + " time steps for " +
        std::to_string(reader->GetNumberOfFrames()) + " frames");
    }
    const double* steps = info->Get(key);
    std::vector<double> times = { steps[0], steps[count / 2], steps[count - 1], steps[0] - 1.0 };
    for (std::size_t i = 1; i < static_cast<std::size_t>(count); ++i)
    {
      if (!(steps[i] > steps[i - 1]))
      {
        Finding("time steps do not increase");
      }
    }
    for (double t : times)
    {
      reader->UpdateTimeStep(t);
      CheckUpdate(reader, log, "UpdateTimeStep()");
    }
  }
  return 0;
}
