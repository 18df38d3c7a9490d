// Times fuzzylite on any engine over the input columns of a .fld or .csv file (the inputs first,
// in the engine's order), as `fuzzy bench` does:
// every point once per run, the median run reported, as one JSON line. With OUTPUTS it also
// writes every output of every point (%.17g, one row per point) for the numbers to be compared.
//   bench_engine ENGINE.fll POINTS.fld RUNS [OUTPUTS]
#include <fl/Headers.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: %s ENGINE.fll POINTS.fld RUNS [OUTPUTS]\n", argv[0]);
        return 2;
    }
    fl::Engine* engine = fl::FllImporter().fromFile(argv[1]);
    std::string status;
    if (!engine->isReady(&status)) {
        std::fprintf(stderr, "%s: not ready: %s\n", argv[1], status.c_str());
        return 1;
    }
    const int runs = std::max(1, std::atoi(argv[3]));
    const std::size_t inputs = engine->numberOfInputVariables();
    std::ifstream fld(argv[2]);
    std::string line;
    std::vector<double> points;
    bool header = true;
    while (std::getline(fld, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::replace(line.begin(), line.end(), ',', ' ');  // CSV or FLD
        if (header) { header = false; continue; }
        std::istringstream row(line);
        for (std::size_t i = 0; i < inputs; ++i) {
            std::string cell;
            row >> cell;
            points.push_back(fl::Op::toScalar(cell));
        }
    }
    const std::size_t n = points.size() / inputs;
    if (n == 0) {
        std::fprintf(stderr, "%s: no points\n", argv[2]);
        return 1;
    }
    std::vector<double> per_run;
    double sink = 0;
    for (int r = 0; r < runs; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        for (std::size_t k = 0; k < n; ++k) {
            for (std::size_t i = 0; i < inputs; ++i) {
                engine->getInputVariable(i)->setValue(points[k * inputs + i]);
            }
            engine->process();
            sink += engine->getOutputVariable(0)->getValue();
        }
        auto t1 = std::chrono::steady_clock::now();
        per_run.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / n);
    }
    std::sort(per_run.begin(), per_run.end());
    if (argc > 4) {
        // A fresh engine: what an engine remembers (lock-previous) must not come from the timing.
        delete engine;
        engine = fl::FllImporter().fromFile(argv[1]);
        std::FILE* out = std::fopen(argv[4], "w");
        if (!out) { std::perror(argv[4]); return 1; }
        for (std::size_t k = 0; k < n; ++k) {
            for (std::size_t i = 0; i < inputs; ++i) {
                engine->getInputVariable(i)->setValue(points[k * inputs + i]);
            }
            engine->process();
            for (std::size_t o = 0; o < engine->numberOfOutputVariables(); ++o) {
                std::fprintf(out, o ? ",%.17g" : "%.17g", engine->getOutputVariable(o)->getValue());
            }
            std::fprintf(out, "\n");
        }
        std::fclose(out);
    }
    std::printf("{\"engine\":\"%s\",\"fuzzylite\":\"%s\",\"ns_per_eval\":%.3f,\"points\":%zu,\"runs\":%d,\"ns_per_eval_min\":%.3f,\"checksum\":\"%.17g\"}\n",
                engine->getName().c_str(), fl::fuzzylite::version().c_str(), per_run[per_run.size() / 2], n,
                runs, per_run[0], sink);
    return 0;
}
