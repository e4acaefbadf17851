/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++, MPI, LIGGGHTS)

Description
    The file protocol of the twoWayFiles data exchange: DEM and CFD run as
    separate programs (own rank counts, possibly own hosts sharing a file
    system) and swap the same per-particle arrays as twoWayMPI, in binary
    (no rounding), through files in an exchange directory:

        dem2cfd.<k>   DEM -> CFD at the start of coupling interval k:
                      dt, x (3n), v (3n), r (n)
        cfd2dem.<k>   CFD -> DEM for interval k: DEM steps to run, whether to
                      write a restart afterwards (and its path), Ksl (n),
                      uf (3n), explicit force (3n)
        stop          CFD finished: the DEM flushes its tables and exits

    Every file is written to <name>.tmp and renamed (atomic on POSIX), so a
    reader never sees half a file; readers poll every millisecond. n is the
    largest atom id (rows by id - 1).

\*---------------------------------------------------------------------------*/

#ifndef demCore_fileExchange_H
#define demCore_fileExchange_H

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>

namespace demCore
{
namespace fileExchange
{

constexpr char magic[8] = {'T', 'K', 'X', 'C', 'H', 'G', '0', '1'};

struct DemState
{
    double dt = 0;
    std::vector<double> x, v, r;
};

struct CfdForces
{
    std::int64_t nSteps = 0;
    std::int64_t writeRestart = 0;
    std::string restartFile;
    std::vector<double> Ksl, uf, f;
};

inline std::string path(const std::string& dir, const std::string& name, long k)
{
    return dir + "/" + name + "." + std::to_string(k);
}

inline bool exists(const std::string& file)
{
    struct stat st;
    return ::stat(file.c_str(), &st) == 0;
}

//- Poll for a file every millisecond; true when it exists, false when the
//  alternative file (e.g. "stop") appears first; throws after timeoutSeconds
inline bool waitFor
(
    const std::string& file,
    const std::string& alternative,
    double timeoutSeconds
)
{
    const auto start = std::chrono::steady_clock::now();
    while (true)
    {
        if (exists(file)) return true;
        if (!alternative.empty() && exists(alternative)) return false;
        const double waited = std::chrono::duration<double>
            (std::chrono::steady_clock::now() - start).count();
        if (waited > timeoutSeconds)
        {
            throw std::runtime_error
            (
                "twoWayFiles: waited " + std::to_string(timeoutSeconds)
              + " s for " + file + " (is the other side running?)"
            );
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

namespace detail
{
    template<class T>
    void put(std::ofstream& os, const T& v)
    {
        os.write(reinterpret_cast<const char*>(&v), sizeof(T));
    }

    inline void putArray(std::ofstream& os, const std::vector<double>& a)
    {
        const std::int64_t n = a.size();
        put(os, n);
        os.write(reinterpret_cast<const char*>(a.data()), n*sizeof(double));
    }

    template<class T>
    void get(std::ifstream& is, T& v, const std::string& file)
    {
        if (!is.read(reinterpret_cast<char*>(&v), sizeof(T)))
        {
            throw std::runtime_error("twoWayFiles: " + file + " is truncated");
        }
    }

    inline void getArray(std::ifstream& is, std::vector<double>& a, const std::string& file)
    {
        std::int64_t n = 0;
        get(is, n, file);
        if (n < 0 || n > (std::int64_t(1) << 34))
        {
            throw std::runtime_error("twoWayFiles: " + file + " has a bad array size");
        }
        a.resize(n);
        if (n && !is.read(reinterpret_cast<char*>(a.data()), n*sizeof(double)))
        {
            throw std::runtime_error("twoWayFiles: " + file + " is truncated");
        }
    }

    inline void openChecked(std::ifstream& is, const std::string& file)
    {
        is.open(file, std::ios::binary);
        char m[8];
        if (!is || !is.read(m, 8) || std::string(m, 8) != std::string(magic, 8))
        {
            throw std::runtime_error("twoWayFiles: " + file + " is not an exchange file");
        }
    }

    inline void commit(const std::string& tmp, const std::string& file)
    {
        if (std::rename(tmp.c_str(), file.c_str()) != 0)
        {
            throw std::runtime_error("twoWayFiles: cannot rename " + tmp + " to " + file);
        }
    }
}

inline void writeDemState(const std::string& file, const DemState& s)
{
    const std::string tmp = file + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os) throw std::runtime_error("twoWayFiles: cannot write " + tmp);
        os.write(magic, 8);
        detail::put(os, s.dt);
        detail::putArray(os, s.x);
        detail::putArray(os, s.v);
        detail::putArray(os, s.r);
        if (!os.flush()) throw std::runtime_error("twoWayFiles: cannot write " + tmp);
    }
    detail::commit(tmp, file);
}

inline DemState readDemState(const std::string& file)
{
    std::ifstream is;
    detail::openChecked(is, file);
    DemState s;
    detail::get(is, s.dt, file);
    detail::getArray(is, s.x, file);
    detail::getArray(is, s.v, file);
    detail::getArray(is, s.r, file);
    return s;
}

inline void writeCfdForces(const std::string& file, const CfdForces& c)
{
    const std::string tmp = file + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os) throw std::runtime_error("twoWayFiles: cannot write " + tmp);
        os.write(magic, 8);
        detail::put(os, c.nSteps);
        detail::put(os, c.writeRestart);
        const std::int64_t len = c.restartFile.size();
        detail::put(os, len);
        os.write(c.restartFile.data(), len);
        detail::putArray(os, c.Ksl);
        detail::putArray(os, c.uf);
        detail::putArray(os, c.f);
        if (!os.flush()) throw std::runtime_error("twoWayFiles: cannot write " + tmp);
    }
    detail::commit(tmp, file);
}

inline CfdForces readCfdForces(const std::string& file)
{
    std::ifstream is;
    detail::openChecked(is, file);
    CfdForces c;
    detail::get(is, c.nSteps, file);
    detail::get(is, c.writeRestart, file);
    std::int64_t len = 0;
    detail::get(is, len, file);
    if (len < 0 || len > 4096) throw std::runtime_error("twoWayFiles: " + file + " has a bad path");
    c.restartFile.resize(len);
    if (len && !is.read(&c.restartFile[0], len))
    {
        throw std::runtime_error("twoWayFiles: " + file + " is truncated");
    }
    detail::getArray(is, c.Ksl, file);
    detail::getArray(is, c.uf, file);
    detail::getArray(is, c.f, file);
    return c;
}

inline void touch(const std::string& file)
{
    const std::string tmp = file + ".tmp";
    { std::ofstream os(tmp); os << "stop\n"; }
    detail::commit(tmp, file);
}

//- What both sides of the protocol track: the exchange folder, how long to
//  wait for the other side, and the coupling interval k (the files' number)
class Endpoint
{
protected:

    std::string dir_;
    double timeout_;
    long k_ = 0;

public:

    Endpoint(const std::string& dir, double timeoutSeconds)
    :
        dir_(dir), timeout_(timeoutSeconds)
    {}

    long interval() const { return k_; }
    const std::string& dir() const { return dir_; }
};


//- The CFD side's sequence: wait for dem2cfd.k, read it (the master then
//  removes cfd2dem.(k-1), read by every DEM rank by then), answer with
//  cfd2dem.k and move on to interval k+1
class CfdEndpoint
:
    public Endpoint
{
public:

    using Endpoint::Endpoint;

    //- false when the DEM side gave up (dem.failed) instead
    bool receiveState(DemState& s, bool master)
    {
        const std::string file = path(dir_, "dem2cfd", k_);
        if (!waitFor(file, dir_ + "/dem.failed", timeout_)) return false;
        s = readDemState(file);
        if (master && k_ > 0) std::remove(path(dir_, "cfd2dem", k_ - 1).c_str());
        return true;
    }

    //- The master writes cfd2dem.k; every rank moves on to interval k+1
    void sendForces(const CfdForces& c, bool master)
    {
        if (master) writeCfdForces(path(dir_, "cfd2dem", k_), c);
        ++k_;
    }
};


//- The DEM side's sequence: dem2cfd.k out (rank 0), then wait for
//  cfd2dem.k (or stop), read it (rank 0 then removes dem2cfd.k, read by
//  every CFD rank by then) and move on to interval k+1
class DemEndpoint
:
    public Endpoint
{
public:

    using Endpoint::Endpoint;

    void sendState(const DemState& s, bool rank0)
    {
        if (rank0) writeDemState(path(dir_, "dem2cfd", k_), s);
    }

    //- false when the CFD side finished (stop) instead
    bool receiveForces(CfdForces& c, bool rank0)
    {
        if (!waitFor(path(dir_, "cfd2dem", k_), dir_ + "/stop", timeout_)) return false;
        c = readCfdForces(path(dir_, "cfd2dem", k_));
        if (rank0) std::remove(path(dir_, "dem2cfd", k_).c_str());
        ++k_;
        return true;
    }

    //- The DEM side failed: tell the CFD side
    void fail() const { touch(dir_ + "/dem.failed"); }
};

} // End namespace fileExchange
} // End namespace demCore

#endif
