#include "review_commands.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>

#include <map>

namespace tofmpi::gui {

namespace {
QString frameText(int frame) { return QCoreApplication::translate("ReviewCommands", "frame %1").arg(frame); }

/// Parameters as comparable text (empty for the defaults).
QByteArray key(const std::optional<tofmpi::GroundTruthParams>& p)
{
    return p ? QJsonDocument(tofmpi::paramsToJson(*p)).toJson(QJsonDocument::Compact) : QByteArray();
}
} // namespace

DecisionCommand::DecisionCommand(ReviewTarget* target, int frame, tofmpi::FrameStatus fromStatus,
                                 std::string fromNote, tofmpi::FrameStatus toStatus,
                                 std::string toNote, std::string action)
    : target_(target), frame_(frame), fromStatus_(fromStatus), toStatus_(toStatus),
      fromNote_(std::move(fromNote)), toNote_(std::move(toNote)), action_(std::move(action))
{
    setText(QCoreApplication::translate("ReviewCommands", "%1 %2")
                .arg(QString::fromStdString(action_), frameText(frame)));
}

void DecisionCommand::redo()
{
    const std::string action = first_ ? action_ : "redo:" + action_;
    applied_ = target_->applyDecision(frame_, toStatus_, toNote_, action);
    if (first_ && !applied_)
        setObsolete(true); // not saved: the stack drops it
    first_ = false;
}

void DecisionCommand::undo()
{
    target_->applyDecision(frame_, fromStatus_, fromNote_, "undo:" + action_);
}

ParamsCommand::ParamsCommand(ReviewTarget* target, std::vector<int> frames,
                             std::vector<std::optional<tofmpi::GroundTruthParams>> before,
                             std::optional<tofmpi::GroundTruthParams> after, std::string action,
                             const QString& text)
    : target_(target), frames_(std::move(frames)), before_(std::move(before)),
      after_(std::move(after)), action_(std::move(action))
{
    setText(text);
}

void ParamsCommand::redo()
{
    const std::string action = first_ ? action_ : "redo:" + action_;
    applied_ = target_->applyParams(frames_, after_, action);
    if (first_ && !applied_)
        setObsolete(true);
    first_ = false;
}

void ParamsCommand::undo()
{
    // Frames that had the same parameters before are restored together (one history entry).
    std::map<QByteArray, std::vector<int>> groups;
    std::map<QByteArray, std::optional<tofmpi::GroundTruthParams>> values;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
        const QByteArray k = key(before_[i]);
        groups[k].push_back(frames_[i]);
        values[k] = before_[i];
    }
    for (const auto& [k, frames] : groups)
        target_->applyParams(frames, values[k], "undo:" + action_);
}

DefaultsCommand::DefaultsCommand(ReviewTarget* target, tofmpi::GroundTruthParams before,
                                 tofmpi::GroundTruthParams after, const QString& text)
    : target_(target), before_(std::move(before)), after_(std::move(after))
{
    setText(text);
}

void DefaultsCommand::redo()
{
    const bool ok = target_->applyDefaults(after_);
    if (first_ && !ok)
        setObsolete(true);
    first_ = false;
}

void DefaultsCommand::undo() { target_->applyDefaults(before_); }

} // namespace tofmpi::gui
