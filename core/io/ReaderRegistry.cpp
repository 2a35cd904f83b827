#include "core/io/ReaderRegistry.h"

#include "core/Error.h"
#include "core/io/ConsensysReader.h"
#include "core/io/GenericCsvReader.h"
#include "core/io/ShimmerCsvReader.h"
#include "core/io/TextFile.h"

namespace inertialab {

const ReaderRegistry& ReaderRegistry::instance()
{
    static const ReaderRegistry registry = [] {
        ReaderRegistry r;
        r.add(std::make_unique<ShimmerCsvReader>());
        r.add(std::make_unique<ConsensysReader>());
        r.add(std::make_unique<GenericCsvReader>());
        return r;
    }();
    return registry;
}

void ReaderRegistry::add(std::unique_ptr<RecordingReader> reader)
{
    readers_.push_back(std::move(reader));
}

const RecordingReader* ReaderRegistry::find(const std::filesystem::path& file) const
{
    const std::string head = TextFile::readHead(file, 4096);
    const RecordingReader* best = nullptr;
    int bestScore = 0;
    for (const auto& reader : readers_) {
        const int s = reader->score(file, head);
        if (s > bestScore) {
            best = reader.get();
            bestScore = s;
        }
    }
    return best;
}

NodeRecording ReaderRegistry::read(const std::filesystem::path& file) const
{
    TextFile::requireFile(file);
    const RecordingReader* reader = find(file);
    if (reader == nullptr) {
        std::string known;
        for (const auto& r : readers_) {
            known += (known.empty() ? "" : ", ") + r->name();
        }
        throw FormatError(
            "the file is not in a format InertiaLab reads (known formats: " + known + ").", file);
    }
    return reader->read(file);
}

} // namespace inertialab
