// What tests record a model's rows and results into: every row of each
// series, the last row only, or the meta results.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "seiche/core/model.h"

namespace seiche::testing {

/// Every row: the values of each series in order, and their units.
class SeriesSink : public TimeSeriesSink {
 public:
  void put(const std::string& name, const std::string& u, double value) override {
    data[name].push_back(value);
    units[name] = u;
  }
  /// The series, empty if it was never written.
  const std::vector<double>& operator[](const std::string& name) const {
    static const std::vector<double> none;
    const auto it = data.find(name);
    return it == data.end() ? none : it->second;
  }
  std::map<std::string, std::vector<double>> data;
  std::map<std::string, std::string> units;
};

/// The last row: each series' latest value and its units, and the names in
/// the order they were written (a row's columns, for one row).
class LastRowSink : public TimeSeriesSink {
 public:
  void put(const std::string& name, const std::string& u, double value) override {
    values[name] = value;
    units[name] = u;
    names.push_back(name);
  }
  /// The value, or a test failure naming the missing series.
  double at(const std::string& name) const {
    const auto it = values.find(name);
    EXPECT_NE(it, values.end()) << name;
    return it == values.end() ? 0.0 : it->second;
  }
  std::map<std::string, double> values;
  std::map<std::string, std::string> units;
  std::vector<std::string> names;
};

/// Meta results: numbers and texts by key.
class MetaRecorder : public MetaSink {
 public:
  void put(const std::string& key, double value, const std::string&) override { values[key] = value; }
  void put_text(const std::string& key, const std::string& value) override { texts[key] = value; }
  std::map<std::string, double> values;
  std::map<std::string, std::string> texts;
};

}  // namespace seiche::testing
