// exogen's generated forward dynamics against Pinocchio's ABA on the same n-link planar chain (issue 16).
//
// Compiled once by bench/pinocchio_aba.py (Pinocchio's headers take minutes), then linked per n with the
// generated kernel and its glue (bench/pinocchio_chain.c: chain_n, chain_params_size, chain_fill, chain_qddot).
// The chain (docs/design.md section 1): link i hangs at absolute angle phi_i = sum_{j<=i} sign_j q_j from
// the downward vertical; its centre of mass d_i along it, inertia I_i about it; gravity g along -y.
// Pinocchio's model: one revolute-z joint per link at the previous link's end, its variable
// sign_i q_i (so tau_pin = sign tau, qddot = sign qddot_pin), each body an Inertia(m, (0, -d, 0), I).
//
// usage: pinocchio_aba time ROUNDS EVALS | count exo|pin EVALS, then g, then per link: sign m l d I
// time: checks both on K inputs (max |a - b| / max |b| <= 1e-10, else exit 1), then ROUNDS interleaved
//   rounds of EVALS evaluations each, the order alternating; prints "agree DEV", "exo NS" and "pin NS"
//   (medians of CPU ns per evaluation). count: EVALS evaluations of one side (callgrind --toggle-collect=
//   loop_exo / loop_pin).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/aba.hpp>

extern "C" {
int chain_n(void);
size_t chain_params_size(void);
void chain_fill(void *P, const double *m, const double *l, const double *d, const double *I, double g);
void chain_qddot(const double *in, const void *params, double *out);
}

enum { K = 64, N_MAX = 16 };
static int N;

struct Inputs {
    std::vector<double> exo[K];                 // q1, qdot1, ..., qn, qdotn, tau1..taun (the kernel's in[])
    Eigen::VectorXd q[K], v[K], tau[K];        // Pinocchio's: sign q, sign qdot, sign tau
};

static pinocchio::Model chain_model(const double *m, const double *l, const double *d, const double *I, double g)
{
    pinocchio::Model model;
    pinocchio::JointIndex parent = 0;
    for (int i = 0; i < N; ++i) {
        const pinocchio::SE3 at(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, i ? -l[i - 1] : 0.0, 0.0));
        parent = model.addJoint(parent, pinocchio::JointModelRZ(), at, "joint" + std::to_string(i + 1));
        const Eigen::Matrix3d inertia = Eigen::Vector3d(I[i], I[i], I[i]).asDiagonal();
        model.appendBodyToJoint(parent, pinocchio::Inertia(m[i], Eigen::Vector3d(0.0, -d[i], 0.0), inertia));
    }
    model.gravity.linear(Eigen::Vector3d(0.0, -g, 0.0));
    return model;
}

static void make_inputs(Inputs &in, const double *sign)
{
    srand(12345);
    for (int k = 0; k < K; ++k) {
        in.q[k].resize(N); in.v[k].resize(N); in.tau[k].resize(N); in.exo[k].resize(3 * N);
        for (int i = 0; i < N; ++i) {
            const double q = 2.0 * rand() / RAND_MAX - 1.0, w = 4.0 * rand() / RAND_MAX - 2.0,
                         tau = 20.0 * rand() / RAND_MAX - 10.0;
            in.exo[k][2 * i] = q; in.exo[k][2 * i + 1] = w; in.exo[k][2 * N + i] = tau;
            in.q[k][i] = sign[i] * q; in.v[k][i] = sign[i] * w; in.tau[k][i] = sign[i] * tau;
        }
    }
}

__attribute__((noinline)) static double loop_exo(const Inputs &in, const void *P, long evals)
{
    double out[N_MAX], sum = 0.0;
    for (long e = 0; e < evals; ++e) {
        chain_qddot(in.exo[e % K].data(), P, out);
        sum += out[0];
    }
    return sum;
}

__attribute__((noinline)) static double loop_pin(const Inputs &in, const pinocchio::Model &model,
                                                 pinocchio::Data &data, long evals)
{
    double sum = 0.0;
    for (long e = 0; e < evals; ++e) {
        const int k = (int)(e % K);
        sum += pinocchio::aba(model, data, in.q[k], in.v[k], in.tau[k])[0];
    }
    return sum;
}

static double agreement(const Inputs &in, const void *P, const pinocchio::Model &model,
                        pinocchio::Data &data, const double *sign)
{
    double worst = 0.0;
    for (int k = 0; k < K; ++k) {
        double out[N_MAX], diff = 0.0, size = 0.0;
        chain_qddot(in.exo[k].data(), P, out);
        const Eigen::VectorXd a = pinocchio::aba(model, data, in.q[k], in.v[k], in.tau[k]);
        for (int i = 0; i < N; ++i) {
            diff = std::max(diff, std::fabs(out[i] - sign[i] * a[i]));
            size = std::max(size, std::fabs(out[i]));
        }
        worst = std::max(worst, diff / size);
    }
    return worst;
}

// CPU time of this thread: on a loaded machine the wall time of a long round grows with the time the
// thread waits for a core, that of a short one less, which would favour the faster side
template <class F> static double ns_per_eval(F f, long evals)
{
    struct timespec a, b;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    volatile double sink = f();
    (void)sink;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    return ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec)) / (double)evals;
}

static double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int main(int argc, char **argv)
{
    N = chain_n();
    const bool timing = argc > 1 && !strcmp(argv[1], "time");
    const int first = 4;                          // time ROUNDS EVALS | count SIDE EVALS, then the numbers
    if (N > N_MAX || argc != first + 1 + 5 * N || (!timing && strcmp(argv[1], "count"))) {
        fprintf(stderr, "usage: %s time ROUNDS EVALS | count exo|pin EVALS, g, then %d x (sign m l d I)\n",
                argv[0], N);
        return 2;
    }
    double sign[N_MAX], m[N_MAX], l[N_MAX], d[N_MAX], I[N_MAX];
    const double g = strtod(argv[first], NULL);
    for (int i = 0; i < N; ++i) {
        const char *const *a = argv + first + 1 + 5 * i;
        sign[i] = strtod(a[0], NULL); m[i] = strtod(a[1], NULL); l[i] = strtod(a[2], NULL);
        d[i] = strtod(a[3], NULL); I[i] = strtod(a[4], NULL);
    }
    std::vector<double> params(chain_params_size() / sizeof(double) + 1, 0.0);
    void *const P = params.data();
    chain_fill(P, m, l, d, I, g);
    const pinocchio::Model model = chain_model(m, l, d, I, g);
    pinocchio::Data data(model);
    static Inputs in;
    make_inputs(in, sign);
    const long evals = atol(argv[3]);
    if (!timing) {
        const double s = !strcmp(argv[2], "exo") ? loop_exo(in, P, evals) : loop_pin(in, model, data, evals);
        printf("%g\n", s);
        return 0;
    }
    const double dev = agreement(in, P, model, data, sign);
    printf("agree %.3e\n", dev);
    if (!(dev <= 1e-10)) {
        fprintf(stderr, "generated qddot and Pinocchio's aba disagree: %.3e relative (> 1e-10)\n", dev);
        return 1;
    }
    std::vector<double> exo, pin, ratio;
    for (int r = 0; r < atoi(argv[2]); ++r) {
        double te, tp;
        auto fe = [&] { return loop_exo(in, P, evals); };
        auto fp = [&] { return loop_pin(in, model, data, evals); };
        if (r % 2 == 0) { te = ns_per_eval(fe, evals); tp = ns_per_eval(fp, evals); }
        else { tp = ns_per_eval(fp, evals); te = ns_per_eval(fe, evals); }
        exo.push_back(te); pin.push_back(tp); ratio.push_back(te / tp);
    }
    printf("exo %.3f\npin %.3f\nratio %.4f\n", median(exo), median(pin), median(ratio));
    return 0;
}
