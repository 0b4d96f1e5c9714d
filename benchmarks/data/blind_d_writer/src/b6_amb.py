from gen import *
c = "ambiguous"
def A(text, st, note=None):
    return R(c, text, st, None, None, None, [], flag="ambiguous", note=note)
RECS = [
A("add a few more robots", S(10, 6), "'a few' has no number"),
A("make it a bit faster", S(8, 5), "'a bit' has no number"),
A("run it at 12", S(10, 6), "number without unit or field"),
A("hmm, what do you think?", S(9, 7), "nothing to act on"),
A("set it to 15", S(12, 8), "field unclear"),
A("Check some robots at 6 Mbps.", S(8, 9), "count unspecified"),
A("Try a bunch more AMRs at a lower rate", S(7, 10), "no numbers for either change"),
A("Let's go with the usual configuration.", S(14, 4), "'usual' is not defined by the state"),
A("Bump it by 2.", S(10, 6), "field unclear"),
A("Could we handle the peak-season load?", S(12, 6, "wh_b"), "load not quantified"),
A("put several more bots on the floor and check", S(9, 4), "'several' has no number"),
A("Change the rate.", S(13, 7), "no target value"),
A("check 9 at 4", S(10, 6), "numbers without units or fields"),
A("Run a slightly smaller fleet with somewhat more bandwidth per robot, thanks", S(15, 5), "vague amounts"),
A("Test with 10.", S(8, 8), "10 of what"),
A("uh same as last tuesday but heavier", S(11, 9), "refers to unknown history"),
]
