// Times fuzzylite on the paper engine (its .fll) over the profile driver's inputs.
#include <fl/Headers.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: %s ENGINE.fll RESOLUTION EVALUATIONS\n", argv[0]);
        return 2;
    }
    fl::Engine* engine = fl::FllImporter().fromFile(argv[1]);
    int resolution = std::atoi(argv[2]);
    long n = std::atol(argv[3]);
    fl::OutputVariable* u = engine->getOutputVariable(0);
    dynamic_cast<fl::IntegralDefuzzifier*>(u->getDefuzzifier())->setResolution(resolution);
    fl::InputVariable* e = engine->getInputVariable(0);
    fl::InputVariable* ec = engine->getInputVariable(1);
    double acc = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < n; ++i) {
        double x = -6.0 + 12.0 * std::fmod(0.5 + 0.7548776662466927 * i, 1.0);
        double y = -6.0 + 12.0 * std::fmod(0.5 + 0.5698402909980532 * i, 1.0);
        e->setValue(x);
        ec->setValue(y);
        engine->process();
        acc += u->getValue();
    }
    auto t1 = std::chrono::steady_clock::now();
    double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
    std::printf("fuzzylite %s resolution %d: %.0f ns/eval (checksum %.10g)\n", fl::fuzzylite::version().c_str(), resolution, ns, acc);
}
