// A flat diagram: block instances with hierarchical names ("plant/chamberA"),
// connections between their ports, and the signals to log. Subsystems are flattened
// into it by the XML loader; tests may build one directly.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/block.h"
#include "framework/error.h"
#include "framework/model/conditional_group.h"

namespace blocksim {

struct BlockInstance {
  std::string path;
  std::string type;
  std::unique_ptr<Block> block;
  SourceLocation where;
};

// One port of one block: `port` indexes the block's inputs or outputs.
struct PortRef {
  int block = -1;
  int port = -1;
  bool operator==(const PortRef&) const = default;
};

struct Connection {
  PortRef from;  // an output
  PortRef to;    // an input
  SourceLocation where;
};

struct LogRequest {
  PortRef signal;  // an output
  std::string column;
  SourceLocation where;
  std::string unit;  // overrides the port's declared unit when not empty
};

class Diagram {
 public:
  explicit Diagram(std::string name = "diagram") : name_(std::move(name)) {}

  const std::string& name() const { return name_; }

  // Adds a block; the path must be new.
  int add_block(std::string path, std::string type, std::unique_ptr<Block> block,
                SourceLocation where = {});
  // Creates a block of a registered type from parameter texts (plain expressions).
  int add(const std::string& type, const std::string& path,
          const std::map<std::string, std::string>& params = {}, SourceLocation where = {});

  // "block.port", or "block" for a block with one output (resp. one input).
  PortRef output(const std::string& spec, const SourceLocation& where = {}) const;
  PortRef input(const std::string& spec, const SourceLocation& where = {}) const;

  void connect(PortRef from, PortRef to, SourceLocation where = {});
  void connect(const std::string& from, const std::string& to, SourceLocation where = {});
  // Logs an output under a CSV column name (default: the spec itself).
  void log(const std::string& signal, std::string column = "", SourceLocation where = {});
  void log(PortRef signal, std::string column, SourceLocation where = {}, std::string unit = "");

  // Marks blocks (group.control, group.end) as a conditional subsystem; they must be
  // in the diagram already. A group inside another comes after it in the list.
  void add_conditional(ConditionalGroup group);
  const std::vector<ConditionalGroup>& conditionals() const { return conditionals_; }

  int find_block(const std::string& path) const;  // -1 if absent
  const std::vector<BlockInstance>& blocks() const { return blocks_; }
  std::vector<BlockInstance>& blocks() { return blocks_; }
  const std::vector<Connection>& connections() const { return connections_; }
  const std::vector<LogRequest>& logs() const { return logs_; }

  std::string output_name(PortRef p) const;  // "plant/piston.x"
  std::string input_name(PortRef p) const;

 private:
  PortRef port(const std::string& spec, const SourceLocation& where, bool is_output) const;

  std::string name_;
  std::vector<BlockInstance> blocks_;
  std::map<std::string, int> index_;
  std::vector<Connection> connections_;
  std::vector<LogRequest> logs_;
  std::vector<ConditionalGroup> conditionals_;  // sorted by control block
};

}  // namespace blocksim
