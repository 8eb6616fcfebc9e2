#pragma once
/// @file local_slurm.h
/// A one-node Slurm cluster on 127.0.0.1 for the cluster test: Debian's munged, slurmctld and
/// slurmd, started by this process in the foreground with a generated slurm.conf in a folder of
/// its own (its own ports, state, spool, logs, munge key and socket). It starts no system service
/// and uses no systemd; stop() ends every process it started, by PID.
///
/// Every process of the cluster (the daemons, slurmstepd, the job scripts and what they run)
/// carries SLURM_CONF=<this cluster's slurm.conf> in its environment: that is how the processes
/// left over and the sockets they listen on are found.

#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

#include <map>
#include <memory>

namespace tofmpi::test {

struct ClientRun {
    int code = -1; ///< -1: it crashed or did not finish in time
    QString out, err;
};

class LocalSlurm {
public:
    /// `root`: an empty folder (made world-searchable: munged insists on it for its socket).
    explicit LocalSlurm(const QString& root);
    ~LocalSlurm();
    LocalSlurm(const LocalSlurm&) = delete;
    LocalSlurm& operator=(const LocalSlurm&) = delete;

    /// The programs of slurm-wlm and munge that are not installed; empty when all are.
    static QStringList missingPrograms();

    /// Generates the configuration for `cpus` CPUs, starts munged, slurmctld and slurmd and waits
    /// for the node to be idle. Returns "" when the cluster is up, otherwise why it cannot run
    /// here (with the daemons' log tails); whatever was started is stopped again.
    QString start(int cpus, int timeoutMs = 60000);

    /// Cancels every job, ends slurmd, slurmctld and munged by PID (SIGTERM, SIGKILL after 10 s)
    /// and then the processes of the cluster still alive. Returns those it had to kill after the
    /// daemons had ended (their description); empty after a clean end.
    QStringList stop();

    /// Runs a Slurm client (sbatch, squeue, scontrol, scancel) or a script that calls them, with
    /// this cluster's environment plus `extra`, in the cluster's folder.
    ClientRun client(const QString& program, const QStringList& args, const QProcessEnvironment& extra = {},
                     int timeoutMs = 60000) const;
    /// The environment of the clients: the caller's without Slurm's variables, plus SLURM_CONF.
    QProcessEnvironment environment() const;

    /// The state and reason of every task of `job` ("12" or "12_3"), by job id ("12_3"), from
    /// squeue (which keeps ended jobs for MinJobAge).
    std::map<QString, std::pair<QString, QString>> states(const QString& job) const;
    /// Waits until no task of `job` is pending, running or completing. False on timeout or when
    /// a task waits for a dependency that can never be met; `why` then says what is left.
    bool waitEnded(const QString& job, int timeoutMs, QString* why = nullptr) const;

    /// The TCP sockets that processes of this cluster listen on, "ADDRESS:PORT pid PID (NAME)";
    /// with `outsideLocalhost` only those not bound to a loopback address (127.0.0.0/8, ::1).
    QStringList listeners(bool outsideLocalhost) const;
    /// The processes alive that belong to this cluster, by PID with their name.
    std::map<long, QString> processes() const;

    const QString& root() const { return root_; }
    const QString& conf() const { return conf_; }
    int controllerPort() const { return ctldPort_; }
    int nodePort() const { return slurmdPort_; }
    QString logTails() const;

private:
    QString root_, conf_, mungeSocket_, host_;
    int ctldPort_ = 0, slurmdPort_ = 0;
    std::unique_ptr<QProcess> munged_, slurmctld_, slurmd_;
    bool startDaemon(std::unique_ptr<QProcess>& p, const QString& program, const QStringList& args,
                     const QString& log);
    QString writeConfig(int cpus);
};

} // namespace tofmpi::test
