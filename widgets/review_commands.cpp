#include "review_commands.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>

#include <map>

namespace tofmpi::gui {

namespace {
QString frameText(int frame) { return QCoreApplication::translate("ReviewCommands", "frame %1").arg(frame); }

const char* const kActions[][2] = {{"accept", QT_TRANSLATE_NOOP("ReviewCommands", "accept")},
                                   {"reject", QT_TRANSLATE_NOOP("ReviewCommands", "reject")},
                                   {"flag", QT_TRANSLATE_NOOP("ReviewCommands", "flag")},
                                   {"note", QT_TRANSLATE_NOOP("ReviewCommands", "note")},
                                   {"reset", QT_TRANSLATE_NOOP("ReviewCommands", "reset")},
                                   {"rule:accept", QT_TRANSLATE_NOOP("ReviewCommands", "accept by rule")},
                                   {"rule:reject", QT_TRANSLATE_NOOP("ReviewCommands", "reject by rule")},
                                   {"rule:flag", QT_TRANSLATE_NOOP("ReviewCommands", "flag by rule")}};

/// Parameters as comparable text (empty for the defaults).
QByteArray key(const std::optional<tofmpi::GroundTruthParams>& p)
{
    return p ? QJsonDocument(tofmpi::paramsToJson(*p)).toJson(QJsonDocument::Compact) : QByteArray();
}
} // namespace

QString actionText(const std::string& action)
{
    for (const char* prefix : {"undo:", "redo:"})
        if (action.rfind(prefix, 0) == 0) {
            const QString inner = actionText(action.substr(5));
            return prefix[0] == 'u' ? QCoreApplication::translate("ReviewCommands", "undo %1").arg(inner)
                                    : QCoreApplication::translate("ReviewCommands", "redo %1").arg(inner);
        }
    for (const auto& a : kActions)
        if (action == a[0])
            return QCoreApplication::translate("ReviewCommands", a[1]);
    return QString::fromStdString(action);
}

DecisionCommand::DecisionCommand(ReviewTarget* target, int frame, tofmpi::FrameStatus fromStatus,
                                 std::string fromNote, tofmpi::FrameStatus toStatus,
                                 std::string toNote, std::string action)
    : target_(target), frame_(frame), fromStatus_(fromStatus), toStatus_(toStatus),
      fromNote_(std::move(fromNote)), toNote_(std::move(toNote)), action_(std::move(action))
{
    setText(QCoreApplication::translate("ReviewCommands", "%1 %2")
                .arg(gui::actionText(action_), frameText(frame)));
}

void DecisionCommand::redo()
{
    if (first_) { // applied and saved before the push
        first_ = false;
        return;
    }
    if (!target_->applyDecision(frame_, toStatus_, toNote_, "redo:" + action_))
        setObsolete(true);
}

void DecisionCommand::undo()
{
    if (!target_->applyDecision(frame_, fromStatus_, fromNote_, "undo:" + action_))
        setObsolete(true);
}

ParamsCommand::ParamsCommand(ReviewTarget* target, std::vector<int> frames,
                             std::vector<std::optional<tofmpi::GroundTruthParams>> before,
                             std::optional<tofmpi::GroundTruthParams> after, std::string action,
                             int focus, const QString& text)
    : target_(target), frames_(std::move(frames)), before_(std::move(before)),
      after_(std::move(after)), action_(std::move(action)), focus_(focus)
{
    setText(text);
}

void ParamsCommand::redo()
{
    if (first_) {
        first_ = false;
        return;
    }
    if (!target_->applyParams(frames_, after_, "redo:" + action_, focus_))
        setObsolete(true);
}

void ParamsCommand::undo()
{
    // Frames that had the same parameters before are restored together (one history entry
    // per distinct value).
    std::map<QByteArray, std::vector<int>> groups;
    std::map<QByteArray, std::optional<tofmpi::GroundTruthParams>> values;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
        const QByteArray k = key(before_[i]);
        groups[k].push_back(frames_[i]);
        values[k] = before_[i];
    }
    bool ok = true;
    for (const auto& [k, frames] : groups)
        ok = target_->applyParams(frames, values[k], "undo:" + action_, focus_) && ok;
    if (!ok)
        setObsolete(true);
}

DefaultsCommand::DefaultsCommand(ReviewTarget* target, tofmpi::GroundTruthParams before,
                                 tofmpi::GroundTruthParams after, const QString& text)
    : target_(target), before_(std::move(before)), after_(std::move(after))
{
    setText(text);
}

void DefaultsCommand::redo()
{
    if (first_) {
        first_ = false;
        return;
    }
    if (!target_->applyDefaults(after_))
        setObsolete(true);
}

void DefaultsCommand::undo()
{
    if (!target_->applyDefaults(before_))
        setObsolete(true);
}

StatusesCommand::StatusesCommand(ReviewTarget* target, std::vector<int> frames,
                                 std::vector<tofmpi::FrameStatus> before, tofmpi::FrameStatus after,
                                 std::string action, std::string note, const QString& text)
    : target_(target), frames_(std::move(frames)), before_(std::move(before)), after_(after),
      action_(std::move(action)), note_(std::move(note))
{
    setText(text);
}

void StatusesCommand::redo()
{
    if (first_) {
        first_ = false;
        return;
    }
    if (!target_->applyStatuses(frames_, after_, "redo:" + action_, note_))
        setObsolete(true);
}

void StatusesCommand::undo()
{
    // One entry per status the frames had before (all pending for Apply to pending).
    std::map<int, std::vector<int>> groups;
    for (std::size_t i = 0; i < frames_.size(); ++i)
        groups[int(before_[i])].push_back(frames_[i]);
    bool ok = true;
    for (const auto& [status, frames] : groups)
        ok = target_->applyStatuses(frames, tofmpi::FrameStatus(status), "undo:" + action_, note_) && ok;
    if (!ok)
        setObsolete(true);
}

} // namespace tofmpi::gui
