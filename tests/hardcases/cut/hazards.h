// Optimiser hazards: each comes as a plain function (what the optimiser may
// see through) and as a MOCKITNOW_MOCKABLE one (the documented rule), with
// callers in the same translation unit. All built at -O2 on every leg.
#ifndef MOCKITNOW_TESTS_HARDCASES_CUT_HAZARDS_H_
#define MOCKITNOW_TESTS_HARDCASES_CUT_HAZARDS_H_

namespace hz {

// Same-TU inlining.
int InlCallee(int x);    // x * 3
int InlCaller(int x);    // InlCallee(x) + 1, same TU
int InlCalleeM(int x);   // MOCKITNOW_MOCKABLE
int InlCallerM(int x);
int XtuCaller(int x);    // InlCallee(x) + 1 from another TU

// Inferred purity: noinline, but the optimiser sees there are no side effects.
int PureCallee(int x);   // x * 5, noinline
int PureCaller(int x);   // PureCallee(x) + PureCallee(x): CSE'd to one call
int PureDiscard(int x);  // PureCallee(x); return x: call deleted
int PureCalleeM(int x);
int PureCallerM(int x);
int PureDiscardM(int x);
// Declared pure: callers in *other* TUs may merge calls too.
__attribute__((pure)) int DeclaredPure(int x);
int DeclaredPureCaller(int x);  // DeclaredPure(x) + DeclaredPure(x), other TU

// Constant return propagated into same-TU callers.
int ConstRet();          // 42, noinline
int ConstRetCaller();    // ConstRet() + 1
int ConstRetM();
int ConstRetCallerM();

// Inferred nothrow: the caller has a cleanup (Guard) around the call.
extern int g_guards_destroyed;
void NothrowCallee(int* p);   // ++*p, noinline: provably cannot throw
int NothrowCaller(int x);     // { Guard g; NothrowCallee(&x); return x; }
void NothrowCalleeM(int* p);
int NothrowCallerM(int x);

// gcc partial inlining: the caller calls Split's body clone
// (`Split(int) [clone .part.0]`) directly, behind Split's entry hook.
int Split(int x);
int SplitCaller(int x);
int SplitM(int x);
int SplitCallerM(int x);
int Heavy(int x);  // other TU

// The same with gcc's cloning put back (hz_clones_on.cpp): calls into
// `.part` / `.constprop` clones bypass the mock and are reported.
int SplitOn(int x);
int SplitOnCaller(int x);        // SplitOn(x) + SplitOn(x + 1)
extern int g_spec_bias;
int Spec(int x, int k);          // sum over i < k of x * i + g_spec_bias * k
int SpecCallerA(int x);          // Spec(x, 7)
int SpecCallerB(int x);          // Spec(x + 1, 7) + 1
struct SraBig { int a, b, c, d, e, f; };
int Sra(const SraBig& b, int unused);  // b.a * 3 + b.c
int SraCaller(int x);                  // Sra({x, 2, x + 1, ...}, 9)

// Self-recursion turned into a loop.
int FactPlain(int n);
int FactM(int n);

// Identical code folding (gcc -fipa-icf; mockitnow_instrument adds
// -fno-ipa-icf). IcfOn* are built with -fipa-icf put back.
int IcfA(int x);
int IcfB(int x);
int IcfOnA(int x);
int IcfOnB(int x);
// Folded by the linker (gold --icf=all) in test_hc_icf_linked.
int IcfLinkA(int x);        // x * 7 + 3
int IcfLinkB(int x);        // x * 7 + 3

// A header-inline function: every TU that uses it emits a copy, the linker
// keeps one (instrumented or not, depending on link order).
inline int HeaderInline(int x) { return x * 11; }
int HeaderInlineUser(int x);  // instrumented TU using it

// Built without instrumentation.
int NotInstrumentedHz(int x);

}  // namespace hz

// The same shapes with no attribute at all, built with mockitnow_instrument's
// default policy (hz_policy.cpp): every call must reach the hook.
namespace hzp {
int Callee(int x);          // x * 3
int Caller(int x);          // Callee(x) + 1
int PureCallee(int x);      // x * 5
int PureCaller(int x);      // PureCallee(x) + PureCallee(x)
int PureDiscard(int x);     // PureCallee(x); return x
int ConstRet();             // 42
int ConstRetCaller();       // ConstRet() + 1
void NothrowCallee(int* p); // ++*p
int NothrowCaller(int x);   // { Guard g; NothrowCallee(&x); return x; }
int Tail(int x);            // return Callee(x): a sibling call (jmp)
extern int g_guards_destroyed;
}  // namespace hzp

#endif  // MOCKITNOW_TESTS_HARDCASES_CUT_HAZARDS_H_
