// progress.h - a progress line for stages that run longer than a second, on a terminal only
// (build logs stay clean).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace ppom::cook {

class Progress {
public:
    Progress(std::string stage, size_t total) : stage_(std::move(stage)), total_(total), tty_(isatty(2)) {}
    void advance()
    {
        ++done_;
        if (!tty_ || total_ == 0) return;
        double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (elapsed < 1.0) return;
        std::fprintf(stderr, "\r%s: %3d%%", stage_.c_str(), int(100.0 * double(done_) / double(total_)));
        shown_ = true;
    }
    void finish()
    {
        if (shown_) std::fprintf(stderr, "\r%s: done\n", stage_.c_str());
        shown_ = false;
    }

private:
    std::string stage_;
    size_t total_ = 0, done_ = 0;
    bool tty_ = false, shown_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace ppom::cook
