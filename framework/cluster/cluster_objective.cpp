#include "framework/cluster/cluster_objective.h"

#include <memory>

#include "framework/cluster/bytes.h"

namespace blocksim::cluster {

ClusterObjective::ClusterObjective(const Session& session, const ExperimentObjective& objective, int jobs)
    : objective_(objective),
      pool_(session, jobs, [this](const std::string& payload) { return prepare(payload); }, jobs) {}

WorkPool::Compute ClusterObjective::prepare(const std::string& payload) const {
  auto points = std::make_shared<std::vector<std::vector<double>>>();
  ByteReader r(payload);
  points->resize(static_cast<size_t>(r.get<std::uint64_t>()));
  for (auto& p : *points) p = r.get_doubles();
  size_t experiments = objective_.experiments().size();
  return [this, points, experiments](size_t item) {
    ExperimentScore s = objective_.evaluate_experiment(item % experiments, (*points)[item / experiments]);
    ByteWriter w;
    w.put<double>(s.value);
    w.put<std::uint8_t>(s.ok ? 1 : 0);
    w.put_string(s.error);
    return w.take();
  };
}

std::vector<Score> ClusterObjective::evaluate(const std::vector<std::vector<double>>& points) {
  size_t experiments = objective_.experiments().size();
  ByteWriter payload;
  payload.put<std::uint64_t>(points.size());
  for (const auto& p : points) payload.put_doubles(p);
  std::vector<size_t> items(points.size() * experiments);
  for (size_t i = 0; i < items.size(); ++i) items[i] = i;
  std::vector<std::vector<ExperimentScore>> scores(points.size(), std::vector<ExperimentScore>(experiments));
  pool_.run_round(payload.bytes(), items, [&](size_t item, const std::string& bytes) {
    ByteReader r(bytes);
    ExperimentScore& s = scores[item / experiments][item % experiments];
    s.value = r.get<double>();
    s.ok = r.get<std::uint8_t>() != 0;
    s.error = r.get_string();
  });
  std::vector<Score> out;
  for (auto& s : scores) out.push_back(objective_.combine(std::move(s)));
  return out;
}

size_t ClusterObjective::batch_points() const {
  size_t experiments = std::max<size_t>(1, objective_.experiments().size());
  size_t threads = static_cast<size_t>(pool_.total_threads());
  return std::max<size_t>(1, (threads + experiments - 1) / experiments);
}

}  // namespace blocksim::cluster
