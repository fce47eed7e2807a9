#include "io/result_writer.h"

#include "core/element_order.h"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace fiberdem {

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

ResultWriter::ResultWriter(const std::string& path, const std::string& config_yaml,
                           const Provenance& p)
    : file_(h5::File::create(path, h5::Sharing::readable)) {
  file_.write_attribute("/", "config", config_yaml);
  write_provenance(p);
}

namespace {

// Path of the series appended under `name` (append_scalar's rule).
std::string series_path(const std::string& name) {
  return name.starts_with('/') ? name : "/timeseries/" + name;
}

// Every group and dataset under `group`, depth first.
void list_objects(const h5::File& f, const std::string& group, std::vector<std::string>& out) {
  for (const std::string& name : f.list(group)) {
    const std::string path = (group == "/" ? "" : group) + "/" + name;
    out.push_back(path);
    if (f.is_group(path)) list_objects(f, path, out);
  }
}

// Removes what is under `group` and not in `keep` (sorted).
void remove_others(h5::File& f, const std::string& group, const std::vector<std::string>& keep) {
  for (const std::string& name : f.list(group)) {
    const std::string path = (group == "/" ? "" : group) + "/" + name;
    if (!std::binary_search(keep.begin(), keep.end(), path))
      f.remove(path);
    else if (f.is_group(path))
      remove_others(f, path, keep);
  }
}

}  // namespace

ResultWriter::ResultWriter(const std::string& path, const ResultPosition& position)
    : file_(h5::File::open_write(path, h5::Sharing::readable)) {
  for (const std::string& object : position.objects)
    if (!file_.exists(object))
      throw h5::H5Error("HDF5 file '" + path + "': '" + object +
                        "' is missing, but was there at the checkpoint");
  remove_others(file_, "/", position.objects);
  for (const auto& [name, rows] : position.series) {
    file_.truncate(series_path(name), rows);
    earlier_series_[name] = rows;
  }
  file_.flush();
}

ResultPosition ResultWriter::position() {
  file_.flush();
  ResultPosition p;
  list_objects(file_, "/", p.objects);
  std::sort(p.objects.begin(), p.objects.end());
  std::map<std::string, std::uint64_t> rows = earlier_series_;
  for (const auto& [name, series] : series_)
    rows[name] = series.rows();
  p.series.assign(rows.begin(), rows.end());
  return p;
}

void ResultWriter::write_provenance(const Provenance& p) {
  const std::string g = "/provenance";
  if (!file_.exists(g)) file_.write_attribute("/", "format", std::string("fiberdem-result-1"));
  file_.write_attribute(g, "version", p.version);
  file_.write_attribute(g, "git_hash", p.git_hash);
  file_.write_attribute(g, "seed", static_cast<std::int64_t>(p.seed));
  file_.write_attribute(g, "threads", static_cast<std::int64_t>(p.threads));
  file_.write_attribute(g, "wall_seconds", p.wall_seconds);
  file_.write_attribute(g, "cpu_seconds", p.cpu_seconds);
  file_.write_attribute(g, "time_step", p.time_step);
  file_.write_attribute(g, "steps", static_cast<std::int64_t>(p.steps));
  file_.write_attribute(g, "elements", static_cast<std::int64_t>(p.elements));
  file_.write_attribute(g, "started", p.started);
  file_.write_attribute(g, "finished", p.finished);
  file_.write_attribute(g, "status", p.status);
  file_.write_attribute(g, "restarts", static_cast<std::int64_t>(p.restarts));
  file_.flush();
}

void ResultWriter::write_topology(const ElementStore& s) {
  // In id order (the set-up order): a fiber starts wherever the owning fiber changes.
  const std::vector<std::uint32_t> order = id_order(s);
  std::vector<std::int64_t> first;
  std::vector<double> half_length(s.size()), radius(s.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || s.fiber[order[k]] != s.fiber[order[k - 1]])
      first.push_back(static_cast<std::int64_t>(k));
    half_length[k] = s.half_length[order[k]];
    radius[k] = s.radius[order[k]];
  }
  first.push_back(static_cast<std::int64_t>(s.size()));
  file_.write_dataset("/fibers/first_element", first, {first.size()});
  file_.write_dataset("/elements/half_length", half_length, {s.size()});
  file_.write_dataset("/elements/radius", radius, {s.size()});
  file_.flush();
}

void ResultWriter::append_scalar(const std::string& name, double value) {
  auto it = series_.find(name);
  if (it == series_.end()) {
    it = series_.emplace(name, file_.appendable(series_path(name))).first;
  }
  it->second.append(value);
}

void ResultWriter::append_positions(const ElementStore& s) {
  auto it = series_.find("positions");
  if (it == series_.end())
    it = series_.emplace("positions", file_.appendable("/timeseries/positions", {s.size(), 3}))
             .first;
  const std::vector<std::uint32_t> order = id_order(s);
  std::vector<double> row(3 * s.size());
  for (std::size_t k = 0; k < s.size(); ++k)
    for (int d = 0; d < 3; ++d)
      row[3 * k + d] = s.position[order[k]][d];
  it->second.append(row.data());
}

void ResultWriter::append_row(const std::string& name, const std::vector<double>& row,
                              const h5::Dims& shape) {
  auto it = series_.find(name);
  if (it == series_.end())
    it = series_.emplace(name, file_.appendable("/timeseries/" + name, shape)).first;
  it->second.append(row.data());
}

void ResultWriter::write_attribute(const std::string& object, const std::string& name,
                                   double value) {
  file_.write_attribute(object, name, value);
}

namespace {

// Positions and orientations in the given element order.
void flatten_state(const ElementStore& s, const std::vector<std::uint32_t>& order,
                   std::vector<double>& x, std::vector<double>& q) {
  const std::size_t n = s.size();
  x.resize(3 * n);
  q.resize(4 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    for (int d = 0; d < 3; ++d)
      x[3 * k + d] = s.position[i][d];
    const Quat& o = s.orientation[i];
    q[4 * k + 0] = o.w();
    q[4 * k + 1] = o.x();
    q[4 * k + 2] = o.y();
    q[4 * k + 3] = o.z();
  }
}

}  // namespace

void ResultWriter::write_snapshot(int k, const ElementStore& s, double time, double strain) {
  const std::string g = "/snapshots/" + std::to_string(k);
  std::vector<double> x, q;
  flatten_state(s, id_order(s), x, q);
  file_.write_dataset(g + "/positions", x, {s.size(), 3});
  file_.write_dataset(g + "/orientations", q, {s.size(), 4});
  file_.write_attribute(g, "time", time);
  file_.write_attribute(g, "strain", strain);
}

void ResultWriter::flush() {
  file_.flush();
}

void ResultWriter::write_dataset(const std::string& path, const std::vector<double>& data,
                                 const h5::Dims& dims) {
  file_.write_dataset(path, data, dims);
}

void ResultWriter::write_int_dataset(const std::string& path, const std::vector<std::int64_t>& data,
                                     const h5::Dims& dims) {
  file_.write_dataset(path, data, dims);
}

void ResultWriter::write_final_state(const ElementStore& s) {
  const std::size_t n = s.size();
  const std::vector<std::uint32_t> order = id_order(s);
  std::vector<double> x, q, v(3 * n), w(3 * n);
  flatten_state(s, order, x, q);
  for (std::size_t k = 0; k < n; ++k)
    for (int d = 0; d < 3; ++d) {
      v[3 * k + d] = s.velocity[order[k]][d];
      w[3 * k + d] = s.angular_velocity[order[k]][d];
    }
  file_.write_dataset("/final/positions", x, {n, 3});
  file_.write_dataset("/final/orientations", q, {n, 4});
  file_.write_dataset("/final/velocities", v, {n, 3});
  file_.write_dataset("/final/angular_velocities", w, {n, 3});
  file_.flush();
}

}  // namespace fiberdem
