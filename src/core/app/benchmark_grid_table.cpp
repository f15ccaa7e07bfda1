#include "rfgo/app/benchmark_grid_table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>

#include "rfgo/common/input_error.h"

namespace rfgo::app {
namespace {

constexpr const char* kColumns = "alpha,scale,mean_squared_residual_m2,rmse_2d_m,availability_percent,residuals";
constexpr const char* kShardTag = "# rfgo grid shard";

std::string exact(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

std::string rangeText(double min, double max, double step) { return exact(min) + ":" + exact(max) + ":" + exact(step); }

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, separator);) items.push_back(item);
  return items;
}

double parseNumber(const std::string& text, const std::string& path, std::size_t line, const std::string& field) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw InputError({path, line, field, "expected a number, got '" + text + "'"});
  }
  return value;
}

void parseRange(const std::string& text, const std::string& path, const std::string& field, double* min, double* max,
                double* step) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() != 3) throw InputError({path, 1, field, "expected MIN:MAX:STEP, got '" + text + "'"});
  *min = parseNumber(parts[0], path, 1, field);
  *max = parseNumber(parts[1], path, 1, field);
  *step = parseNumber(parts[2], path, 1, field);
}

/// "# rfgo grid shard K/N alpha A scale S" into `file`.
void parseShardLine(const std::string& line, GridShardFile* file) {
  std::istringstream words(line.substr(std::string(kShardTag).size()));
  std::string part, alpha_word, alpha, scale_word, scale;
  words >> part >> alpha_word >> alpha >> scale_word >> scale;
  const std::size_t slash = part.find('/');
  if (slash == std::string::npos || alpha_word != "alpha" || scale_word != "scale") {
    throw InputError({file->path, 1, "shard", "expected '" + std::string(kShardTag) + " K/N alpha MIN:MAX:STEP scale MIN:MAX:STEP'"});
  }
  file->shard.part = static_cast<std::size_t>(parseNumber(part.substr(0, slash), file->path, 1, "shard"));
  file->shard.parts = static_cast<std::size_t>(parseNumber(part.substr(slash + 1), file->path, 1, "shard"));
  if (file->shard.parts < 1 || file->shard.part < 1 || file->shard.part > file->shard.parts) {
    throw InputError({file->path, 1, "shard", "part " + part + " is not K/N with 1 <= K <= N"});
  }
  parseRange(alpha, file->path, "alpha", &file->grid.alpha_min, &file->grid.alpha_max, &file->grid.alpha_step);
  parseRange(scale, file->path, "scale", &file->grid.scale_min, &file->grid.scale_max, &file->grid.scale_step);
}

GridPointResult parsePointRow(const std::string& row, const std::string& path, std::size_t line) {
  const std::vector<std::string> cells = split(row, ',');
  if (cells.size() != 6) throw InputError({path, line, "row", "expected 6 columns (" + std::string(kColumns) + ")"});
  GridPointResult point;
  point.alpha = parseNumber(cells[0], path, line, "alpha");
  point.scale = parseNumber(cells[1], path, line, "scale");
  point.mean_squared_residual_m2 = parseNumber(cells[2], path, line, "mean_squared_residual_m2");
  point.rmse_2d_m = parseNumber(cells[3], path, line, "rmse_2d_m");
  point.availability_percent = parseNumber(cells[4], path, line, "availability_percent");
  point.residuals = static_cast<std::size_t>(parseNumber(cells[5], path, line, "residuals"));
  return point;
}

bool sameGrid(const robust::GridSearchOptions& a, const robust::GridSearchOptions& b) {
  return a.alpha_min == b.alpha_min && a.alpha_max == b.alpha_max && a.alpha_step == b.alpha_step &&
         a.scale_min == b.scale_min && a.scale_max == b.scale_max && a.scale_step == b.scale_step;
}

const GridPointResult* pointAt(const GridSearchRun& run, double alpha, double scale) {
  for (const GridPointResult& p : run.points) {
    if (std::abs(p.alpha - alpha) < 1e-9 && std::abs(p.scale - scale) < 1e-9) return &p;
  }
  return nullptr;
}

}  // namespace

void writeGridCsv(std::ostream& out, const std::vector<GridPointResult>& points) {
  out << kColumns << "\n";
  for (const GridPointResult& p : points) {
    out << p.alpha << "," << p.scale << "," << p.mean_squared_residual_m2 << "," << p.rmse_2d_m << "," << p.availability_percent
        << "," << p.residuals << "\n";
  }
}

void writeGridSummary(std::ostream& out, const GridSearchRun& run) {
  char line[256];
  if (run.selection.found) {
    const GridPointResult* chosen = pointAt(run, run.selection.best.alpha, run.selection.best.scale);
    std::snprintf(line, sizeof(line), "chosen by the mean squared pseudorange residual: alpha %.2f, c %.2f: objective %.3f m^2, 2D RMSE %.2f m\n",
                  chosen->alpha, chosen->scale, chosen->mean_squared_residual_m2, chosen->rmse_2d_m);
    out << line;
  }
  if (const GridPointResult* paper = pointAt(run, -0.75, 1.2)) {
    std::snprintf(line, sizeof(line), "paper's point alpha -0.75, c 1.2: objective %.3f m^2, 2D RMSE %.2f m\n",
                  paper->mean_squared_residual_m2, paper->rmse_2d_m);
    out << line;
  } else {
    out << "the paper's alpha -0.75 is not on the grid; nearest points are in grid.csv\n";
  }
  const GridPointResult* best_rmse = nullptr;
  for (const GridPointResult& p : run.points) {
    if (std::isfinite(p.rmse_2d_m) && (!best_rmse || p.rmse_2d_m < best_rmse->rmse_2d_m)) best_rmse = &p;
  }
  if (best_rmse) {
    std::snprintf(line, sizeof(line), "least 2D RMSE on the grid: alpha %.2f, c %.2f: %.2f m (objective %.3f m^2)\n",
                  best_rmse->alpha, best_rmse->scale, best_rmse->rmse_2d_m, best_rmse->mean_squared_residual_m2);
    out << line;
  }
}

std::string gridShardFileName(const GridShard& shard) {
  return "grid_shard_" + std::to_string(shard.part) + "_of_" + std::to_string(shard.parts) + ".csv";
}

void writeGridShardCsv(std::ostream& out, const GridSearchRun& run, const GridShard& shard,
                       const robust::GridSearchOptions& grid) {
  out << kShardTag << " " << shard.part << "/" << shard.parts << " alpha "
      << rangeText(grid.alpha_min, grid.alpha_max, grid.alpha_step) << " scale "
      << rangeText(grid.scale_min, grid.scale_max, grid.scale_step) << "\n"
      << kColumns << "\n";
  for (const GridPointResult& p : run.points) {
    out << exact(p.alpha) << "," << exact(p.scale) << "," << exact(p.mean_squared_residual_m2) << "," << exact(p.rmse_2d_m)
        << "," << exact(p.availability_percent) << "," << p.residuals << "\n";
  }
}

GridShardFile readGridShardCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, "", "cannot open the grid part file"});
  GridShardFile file;
  file.path = path;
  std::string line;
  if (!std::getline(in, line) || line.rfind(kShardTag, 0) != 0) {
    throw InputError({path, 1, "shard", "not a grid part file (no '" + std::string(kShardTag) + "' first line)"});
  }
  parseShardLine(line, &file);
  if (!std::getline(in, line) || line != kColumns) throw InputError({path, 2, "columns", "expected " + std::string(kColumns)});
  for (std::size_t number = 3; std::getline(in, line); ++number) {
    if (!line.empty()) file.points.push_back(parsePointRow(line, path, number));
  }
  return file;
}

GridSearchRun mergeGridShards(const std::vector<GridShardFile>& parts) {
  if (parts.empty()) throw InputError({"--merge-grid", 0, "", "no grid part file given"});
  const GridShardFile& first = parts.front();
  std::vector<const GridShardFile*> by_part(first.shard.parts, nullptr);
  for (const GridShardFile& file : parts) {
    if (file.shard.parts != first.shard.parts || !sameGrid(file.grid, first.grid)) {
      throw InputError({file.path, 1, "shard", "belongs to another grid or split than " + first.path});
    }
    const GridShardFile*& slot = by_part[file.shard.part - 1];
    if (slot) throw InputError({file.path, 1, "shard", "part " + std::to_string(file.shard.part) + " is also in " + slot->path});
    slot = &file;
  }
  GridSearchRun run;
  run.points = gridPoints(first.grid);
  std::vector<std::size_t> next_in_part(first.shard.parts, 0);
  for (std::size_t g = 0; g < run.points.size(); ++g) {
    const std::size_t part = g % first.shard.parts;
    if (!by_part[part]) throw InputError({"--merge-grid", 0, "shard", "part " + std::to_string(part + 1) + "/" + std::to_string(first.shard.parts) + " is missing"});
    const GridShardFile& file = *by_part[part];
    const std::size_t k = next_in_part[part]++;
    if (k >= file.points.size() || std::abs(file.points[k].alpha - run.points[g].alpha) > 1e-9 ||
        std::abs(file.points[k].scale - run.points[g].scale) > 1e-9) {
      throw InputError({file.path, k + 3, "alpha,scale", "expected the point alpha " + exact(run.points[g].alpha) + ", c " +
                                                         exact(run.points[g].scale) + " of this part here"});
    }
    run.points[g] = file.points[k];
  }
  for (std::size_t part = 0; part < by_part.size(); ++part) {
    if (next_in_part[part] != by_part[part]->points.size()) {
      throw InputError({by_part[part]->path, next_in_part[part] + 3, "row", "more rows than the part's grid points"});
    }
  }
  run.selection = selectGridPoint(run.points, first.grid);
  return run;
}

}  // namespace rfgo::app
