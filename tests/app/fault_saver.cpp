// The process tst_faults kills with SIGKILL: it saves a session's annotations, mounting
// corrections and video offsets over and over, as the workbench does while a user annotates.
// Version v of each file is recognisable whole: kAnnotations annotations, each with the text
// "v=<v>"; a roll of 1 + v mod 179 degrees; a video offset of v ms. Usage: fault_saver SESSION
// FIRST_VERSION (prints "saving" once it starts, then never stops on its own).

#include "core/annotate/AnnotationFile.h"
#include "core/annotate/AnnotationSet.h"
#include "core/body/MountingSettings.h"
#include "core/video/VideoSyncSettings.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

constexpr int kAnnotations = 20;

int main(int argc, char** argv)
{
    using namespace inertialab;
    if (argc != 3) {
        std::fprintf(stderr, "usage: fault_saver SESSION FIRST_VERSION\n");
        return 2;
    }
    const std::filesystem::path session = argv[1];
    const long first = std::strtol(argv[2], nullptr, 10);
    std::printf("saving\n");
    std::fflush(stdout);
    AnnotationSet set;
    for (int i = 0; i < kAnnotations; ++i) {
        Annotation a;
        a.tier = "notes";
        a.label = "note";
        a.begin = a.end = i * 1'000'000'000LL;
        set.add(a);
    }
    for (long v = first;; ++v) {
        for (Annotation a : set.annotations()) {
            a.text = "v=" + std::to_string(v);
            set.update(a);
        }
        AnnotationFile::save(set, AnnotationFile::pathIn(session));
        MountingSettings m;
        m.corrections[1].rollDeg = static_cast<double>(1 + v % 179); // never 0: left out
        m.save(MountingSettings::pathIn(session));
        VideoSyncSettings s;
        s.offsets["videos/front.mp4"] = v * 1'000'000;
        s.save(VideoSyncSettings::pathIn(session));
    }
}
