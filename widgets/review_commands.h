#pragma once
/// @file review_commands.h
/// Undoable review edits for the studio's QUndoStack: a decision (status and note of one
/// frame), a parameter edit (the parameters of one or more frames) and a change of the
/// project's defaults. A command is pushed only after its change was saved (its first redo()
/// does nothing), so a failed save leaves the stack - and its redo history - as it was. Undo
/// and redo go through a ReviewTarget, which saves at once; they are written to the project's
/// audit trail as "undo:ACTION" and "redo:ACTION" (the history is never rewritten). An undo or
/// redo that cannot be saved makes its command obsolete (the stack drops it).

#include "review/project.h"

#include <QString>
#include <QUndoCommand>

#include <optional>
#include <string>
#include <vector>

namespace tofmpi::gui {

/// An audit-trail action ("accept", "undo:flag", ...) in the user-interface language.
QString actionText(const std::string& action);

/// What the commands act on (the main window). Each call saves the project; false when the
/// change could not be saved (the target reported the error; the project is unchanged).
class ReviewTarget {
public:
    virtual ~ReviewTarget() = default;
    virtual bool applyDecision(int frame, tofmpi::FrameStatus status, const std::string& note,
                               const std::string& action) = 0;
    /// `focus`: the frame to show afterwards (the one the edit was made on).
    virtual bool applyParams(const std::vector<int>& frames,
                             const std::optional<tofmpi::GroundTruthParams>& params,
                             const std::string& action, int focus) = 0;
    virtual bool applyDefaults(const tofmpi::GroundTruthParams& params) = 0;
    /// Several frames' status as one decision (ReviewProject::setStatuses).
    virtual bool applyStatuses(const std::vector<int>& frames, tofmpi::FrameStatus status,
                               const std::string& action, const std::string& note) = 0;
};

class DecisionCommand : public QUndoCommand {
public:
    DecisionCommand(ReviewTarget* target, int frame, tofmpi::FrameStatus fromStatus,
                    std::string fromNote, tofmpi::FrameStatus toStatus, std::string toNote,
                    std::string action);
    void undo() override;
    void redo() override;

private:
    ReviewTarget* target_;
    int frame_;
    tofmpi::FrameStatus fromStatus_, toStatus_;
    std::string fromNote_, toNote_, action_;
    bool first_ = true;
};

class ParamsCommand : public QUndoCommand {
public:
    /// `before[i]` is what frames[i] had (empty: the defaults); `focus` the frame it was made on.
    ParamsCommand(ReviewTarget* target, std::vector<int> frames,
                  std::vector<std::optional<tofmpi::GroundTruthParams>> before,
                  std::optional<tofmpi::GroundTruthParams> after, std::string action, int focus,
                  const QString& text);
    void undo() override;
    void redo() override;

private:
    ReviewTarget* target_;
    std::vector<int> frames_;
    std::vector<std::optional<tofmpi::GroundTruthParams>> before_;
    std::optional<tofmpi::GroundTruthParams> after_;
    std::string action_;
    int focus_;
    bool first_ = true;
};

/// The project's default parameters (used by every frame without its own).
class DefaultsCommand : public QUndoCommand {
public:
    DefaultsCommand(ReviewTarget* target, tofmpi::GroundTruthParams before,
                    tofmpi::GroundTruthParams after, const QString& text);
    void undo() override;
    void redo() override;

private:
    ReviewTarget* target_;
    tofmpi::GroundTruthParams before_, after_;
    bool first_ = true;
};

/// The status of several frames set as one step (Apply to pending): one audit-trail entry
/// naming the rule, one undo.
class StatusesCommand : public QUndoCommand {
public:
    /// `before[i]` is what frames[i] had.
    StatusesCommand(ReviewTarget* target, std::vector<int> frames, std::vector<tofmpi::FrameStatus> before,
                    tofmpi::FrameStatus after, std::string action, std::string note, const QString& text);
    void undo() override;
    void redo() override;

private:
    ReviewTarget* target_;
    std::vector<int> frames_;
    std::vector<tofmpi::FrameStatus> before_;
    tofmpi::FrameStatus after_;
    std::string action_, note_;
    bool first_ = true;
};

} // namespace tofmpi::gui
