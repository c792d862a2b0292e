// The core's RunContext: what one component instance sees while it runs, and the checks its
// outputs must pass before they leave it.
#pragma once

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "maic/plugin.hpp"

namespace maic {

// Where progress and warnings go (the terminal, a log, nothing).
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void report(const std::string& instance, double fraction, std::string_view message) = 0;
  virtual void warn(const std::string& instance, std::string_view message) = 0;
};

class InstanceContext;

// What one instance's run gave: its outputs, or the error it threw ("interrupted" for Cancelled).
struct InstanceOutcome {
  std::map<std::string, Datum> outputs;
  std::vector<std::string> warnings;
  std::string error;  // empty: it succeeded
  bool cancelled = false;
};
// Runs ctx and catches whatever it throws (the executor's local runs and the MPI workers').
InstanceOutcome run_instance(InstanceContext& ctx);

class InstanceContext final : public RunContext {
 public:
  InstanceContext(const Component& component, const Params& params,
                  std::map<std::string, const Datum*, std::less<>> inputs, std::uint64_t seed,
                  int threads, std::filesystem::path workflow_dir, std::filesystem::path output_dir,
                  std::string instance_name, ProgressSink* sink, const std::atomic<bool>* cancel);

  const Params& params() const override { return params_; }
  bool has_input(std::string_view port) const override;
  const Table& table(std::string_view port) const override;
  const Scalar& scalar(std::string_view port) const override;
  void set_output(std::string_view port, Table t) override;
  void set_output(std::string_view port, Scalar s) override;
  std::uint64_t seed() const override { return seed_; }
  int threads() const override { return threads_; }
  void progress(double fraction, std::string_view message) override;
  bool cancelled() const override { return cancel_ && cancel_->load(); }
  void warn(std::string_view message) override;
  const std::filesystem::path& workflow_dir() const override { return workflow_dir_; }
  const std::filesystem::path& output_dir() const override { return output_dir_; }
  const std::string& instance_name() const override { return name_; }
  int mpi_communicator() const override { return comm_; }
  // The communicator an MPI-parallel instance runs on (mpi_pool.cpp), as a Fortran handle.
  void set_communicator(int fortran_handle) { comm_ = fortran_handle; }

  // Runs the component and checks its outputs: every declared output set, tables satisfy their
  // schema, units are SI and of the declared dimension. Throws maic::Error otherwise.
  std::map<std::string, Datum> run();
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  const PortSpec* output_spec(std::string_view port) const;
  const Datum& input(std::string_view port) const;

  const Component& component_;
  const Params& params_;
  std::map<std::string, const Datum*, std::less<>> inputs_;
  std::uint64_t seed_;
  int threads_;
  std::filesystem::path workflow_dir_;
  std::filesystem::path output_dir_;
  std::string name_;
  ProgressSink* sink_;
  const std::atomic<bool>* cancel_;
  int comm_ = kNoCommunicator;
  std::map<std::string, Datum> outputs_;
  std::vector<std::string> warnings_;
  std::mutex warn_mu_;
};

// Checks a datum against a port: kind, schema, SI units of the right dimension. Returns the
// problems (empty if none).
std::vector<std::string> port_violations(const PortSpec& port, const Datum& d);

}  // namespace maic
