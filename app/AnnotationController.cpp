#include "app/AnnotationController.h"

#include "app/AnnotationSetCommand.h"
#include "core/Error.h"
#include "core/annotate/AnnotationFile.h"
#include "core/annotate/AnnotationImport.h"

#include <QDateTime>
#include <QSettings>
#include <QUndoStack>

namespace inertialab {

AnnotationController::AnnotationController(QUndoStack* undo, QObject* parent)
    : QObject(parent)
    , undo_(undo)
{
    autosave_.setSingleShot(true);
    autosave_.setInterval(kAutosaveMs);
    connect(&autosave_, &QTimer::timeout, this, &AnnotationController::saveNow);
    const QSettings settings;
    author_ =
        settings.value("annotations/author", qEnvironmentVariable("USER", "annotator")).toString();
}

AnnotationController::~AnnotationController()
{
    if (dirty_) {
        saveNow(); // the window went without closing the session first
    }
}

QString AnnotationController::open(const std::filesystem::path& sessionFolder,
                                   const std::optional<std::filesystem::path>& manifestFile)
{
    close();
    file_ = AnnotationFile::pathIn(sessionFolder);
    AnnotationSet set;
    QString problem;
    unreadable_ = false;
    try {
        std::error_code ec;
        if (std::filesystem::exists(file_, ec)) {
            unreadable_ = true; // until it has been read
            set = AnnotationFile::load(file_);
            unreadable_ = false;
        } else if (manifestFile) {
            AnnotationImport::read(
                manifestFile->is_absolute() ? *manifestFile : sessionFolder / *manifestFile, set);
        }
    } catch (const Error& e) {
        problem = QString::fromStdString(e.what());
        set = AnnotationSet();
    }
    set_ = std::move(set);
    dirty_ = false;
    selected_.clear();
    markIn_.reset();
    if (!set_.tiers().empty()) {
        currentTier_ = set_.tiers().front();
    }
    if (!set_.vocabulary().contains(currentLabel_) && !set_.vocabulary().entries().empty()) {
        currentLabel_ = set_.vocabulary().entries().front().value;
    }
    emit changed();
    emit selectionChanged({});
    emit markInChanged();
    emit currentChanged();
    return problem;
}

void AnnotationController::close()
{
    if (dirty_ && !saveNow() && !file_.empty()) {
        // Not lost: a copy where it can be written, named in the message.
        if (!keepRecoveryCopy().empty()) {
            emit message(tr("The annotations could not be saved in the session; they were "
                            "written to %1.")
                             .arg(QString::fromStdString(recovery_.string())));
        }
    }
    autosave_.stop();
    file_.clear();
    set_ = AnnotationSet();
    dirty_ = false;
    selected_.clear();
    markIn_.reset();
    emit changed();
}

std::filesystem::path AnnotationController::keepRecoveryCopy()
{
    if (recovery_.empty()) {
        recovery_ = std::filesystem::temp_directory_path() /
                    ("inertialab-annotations-" +
                     std::to_string(QDateTime::currentSecsSinceEpoch()) + ".json");
    }
    try {
        AnnotationFile::save(set_, recovery_);
    } catch (const std::exception& e) {
        emit message(tr("The annotations could not be saved: %1").arg(e.what()));
        recovery_.clear();
    }
    return recovery_;
}

bool AnnotationController::saveNow()
{
    autosave_.stop();
    if (!dirty_) {
        return true; // nothing waits: an unread file on disk is left as it is
    }
    if (file_.empty()) {
        return false;
    }
    try {
        if (unreadable_) {
            // The file that could not be read is kept beside, never overwritten.
            std::filesystem::path aside = file_;
            aside += ".unreadable-" + std::to_string(QDateTime::currentSecsSinceEpoch());
            std::filesystem::rename(file_, aside);
            unreadable_ = false;
            emit message(tr("The annotation file that could not be read was kept as %1.")
                             .arg(QString::fromStdString(aside.string())));
        }
        AnnotationFile::save(set_, file_);
    } catch (const std::exception& e) {
        lastSaveError_ = QString::fromUtf8(e.what());
        emit message(tr("The annotations were not saved: %1").arg(lastSaveError_));
        autosave_.start(5 * kAutosaveMs); // dirty_ stays: tried again
        return false;
    }
    lastSaveError_.clear();
    dirty_ = false;
    emit saved(QString::fromStdString(file_.string()));
    return true;
}

void AnnotationController::setAuthor(const QString& author)
{
    author_ = author.trimmed().isEmpty() ? QStringLiteral("annotator") : author.trimmed();
    QSettings().setValue("annotations/author", author_);
}

void AnnotationController::setCurrentTier(const std::string& tier)
{
    currentTier_ = tier;
    emit currentChanged();
}

void AnnotationController::setCurrentLabel(const std::string& label)
{
    currentLabel_ = label;
    emit currentChanged();
}

void AnnotationController::select(const std::string& id)
{
    if (id == selected_) {
        return;
    }
    selected_ = id;
    emit selectionChanged(QString::fromStdString(id));
}

void AnnotationController::setMarkIn(std::optional<TimeNs> t)
{
    markIn_ = t;
    emit markInChanged();
}

std::optional<std::string> AnnotationController::markOut(TimeNs t)
{
    const TimeNs in = markIn_.value_or(t);
    auto id = create(currentTier_, {std::min(in, t), std::max(in, t)});
    if (id) {
        setMarkIn(std::nullopt);
    }
    return id;
}

void AnnotationController::stamp(Annotation& a, bool isNew) const
{
    const std::string now = utcNowIso8601();
    a.author = author_.toStdString();
    a.modified = now;
    if (isNew || a.created.empty()) {
        a.created = now;
    }
}

void AnnotationController::apply(const AnnotationSet& set)
{
    // Ids are never given out twice, not even after an undo took an annotation back.
    const long nextId = set_.nextIdNumber();
    set_ = set;
    set_.reserveIdsBelow(nextId);
    if (!selected_.empty() && set_.find(selected_) == nullptr) {
        selected_.clear();
        emit selectionChanged({});
    }
    dirty_ = true;
    if (!autosave_.isActive()) {
        // Not restarted by later edits: saved within a second of the first.
        autosave_.start(kAutosaveMs);
    }
    emit changed();
}

void AnnotationController::commit(const QString& text, AnnotationSet after)
{
    undo_->push(new AnnotationSetCommand(text, set_, std::move(after),
                                         [this](const AnnotationSet& s) { apply(s); }));
}

bool AnnotationController::attempt(const QString& what,
                                   const std::function<void(AnnotationSet&)>& edit)
{
    if (!isOpen()) {
        emit message(tr("Open a session to annotate it."));
        return false;
    }
    AnnotationSet after = set_;
    try {
        edit(after);
    } catch (const Error& e) {
        emit message(tr("%1: %2").arg(what, QString::fromStdString(e.what())));
        return false;
    }
    commit(what, std::move(after));
    return true;
}

std::optional<std::string> AnnotationController::create(const std::string& tier, TimeRange range)
{
    Annotation a;
    a.tier = tier.empty() ? currentTier_ : tier;
    a.label = currentLabel_;
    a.begin = range.begin;
    a.end = range.end;
    stamp(a, true);
    std::string id;
    if (!attempt(tr("New annotation"), [&](AnnotationSet& s) { id = s.add(a); })) {
        return std::nullopt;
    }
    select(id);
    return id;
}

bool AnnotationController::setTimes(const std::string& id, TimeRange range)
{
    const Annotation* old = set_.find(id);
    if (old == nullptr || (old->begin == range.begin && old->end == range.end)) {
        return false;
    }
    Annotation a = *old;
    a.begin = range.begin;
    a.end = range.end;
    stamp(a, false);
    return attempt(tr("Move annotation"), [&](AnnotationSet& s) { s.update(a); });
}

bool AnnotationController::replace(Annotation annotation)
{
    const Annotation* old = set_.find(annotation.id);
    if (old == nullptr) {
        // Gone while its dialog was open: a proposal replaced its tier, or another session.
        emit message(tr("Edit annotation: it was removed while you edited it (a new proposal "
                        "replaces its tier); your changes were not applied."));
        return false;
    }
    if (*old == annotation) {
        return false;
    }
    stamp(annotation, false);
    return attempt(tr("Edit annotation"), [&](AnnotationSet& s) {
        s.addTier(annotation.tier);
        s.update(annotation);
    });
}

bool AnnotationController::remove(const std::string& id)
{
    if (set_.find(id) == nullptr) {
        return false;
    }
    return attempt(tr("Delete annotation"), [&](AnnotationSet& s) { s.remove(id); });
}

bool AnnotationController::addTier(const std::string& name)
{
    bool added = false;
    const bool ok = attempt(tr("New tier"), [&](AnnotationSet& s) { added = s.addTier(name); });
    if (ok && added) {
        setCurrentTier(name);
    }
    return ok && added;
}

bool AnnotationController::replaceTier(const std::string& tier, std::vector<Annotation> annotations,
                                       const QString& what)
{
    return attempt(what, [&](AnnotationSet& s) { s.replaceTier(tier, std::move(annotations)); });
}

bool AnnotationController::import(const std::filesystem::path& file)
{
    return attempt(tr("Import %1").arg(QString::fromStdString(file.filename().string())),
                   [&](AnnotationSet& s) { AnnotationImport::read(file, s); });
}

bool AnnotationController::moveTier(const std::string& from, const std::string& to)
{
    std::vector<Annotation> moved;
    for (const Annotation& a : set_.annotations()) {
        if (a.tier == from) {
            moved.push_back(a);
        }
    }
    if (moved.empty() || from == to) {
        return false;
    }
    return attempt(tr("Accept the tier %1").arg(QString::fromStdString(from)),
                   [&](AnnotationSet& s) {
                       for (Annotation& a : moved) {
                           a.tier = to;
                           stamp(a, false);
                           s.update(a);
                       }
                       s.removeTier(from);
                   });
}

bool AnnotationController::accept(const std::string& id)
{
    const Annotation* old = set_.find(id);
    if (old == nullptr) {
        return false;
    }
    Annotation a = *old;
    a.tier = kReviewTier;
    // A fall stays a fall; anything else proposed here is a near-fall.
    a.label = old->label == AnnotationVocabulary::kFall ? AnnotationVocabulary::kFall
                                                        : AnnotationVocabulary::kNearFall;
    stamp(a, false);
    return attempt(tr("Accept near-fall candidate"), [&](AnnotationSet& s) {
        s.addTier(a.tier);
        s.update(a);
    });
}

bool AnnotationController::reject(const std::string& id)
{
    if (set_.find(id) == nullptr) {
        return false;
    }
    return attempt(tr("Reject near-fall candidate"), [&](AnnotationSet& s) { s.remove(id); });
}

} // namespace inertialab
