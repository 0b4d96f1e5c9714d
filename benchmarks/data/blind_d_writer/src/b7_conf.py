from gen import *
c = "conflicting"
def C(text, st, note=None):
    return R(c, text, st, None, None, None, [], flag="conflicting", note=note)
RECS = [
C("Increase to 6 robots.", S(10, 8), "'increase' contradicts state 10"),
C("Keep the fleet at 12 and add 3 robots.", S(12, 5), "count fixed and changed"),
C("find the highest rate we can get while keeping the rate as low as possible", S(8, 6), "rate maximised and minimised"),
C("Run 10 robots at 5 Mbps and 8 Mbps.", S(9, 7), "two rates, no correction cue"),
C("Check 12 robots at 7 Mbps; keep every robot running, but drop robots first if it fails.", S(12, 6), "contradictory priority cues"),
C("Lower the rate to 9 Mbps.", S(10, 6), "'lower' contradicts state 6"),
C("Fix the count at 14 and find the max number of robots at 6 Mbps.", S(14, 6), "count fixed and maximised"),
C("Check 16 robots at 4 Mbps, reroute if needed, but no detours.", S(12, 4), "detours allowed and forbidden"),
C("Hold the rate at 7 Mbps and push the rate as high as possible.", S(10, 7), "rate fixed and maximised"),
C("reduce the fleet to 18", S(14, 6, "wh_c"), "'reduce' contradicts state 14"),
C("as many robots as possible but also as few as possible, at 6 Mbps", S(10, 6), "count maximised and minimised"),
C("Keep the rate exactly where it is and raise it by 2 Mbps", S(11, 8), "rate fixed and changed"),
C("Check 9 robots at 10 Mbps. Prefer lowering the rate over dropping robots, and prefer dropping robots over lowering the rate.", S(9, 6), "contradictory priority order"),
C("Double the fleet to 15.", S(10, 6), "double of 10 is 20, not 15"),
C("Check 13 robots at 6 Mbps on wh_b and on wh_c.", S(10, 6), "two scenes"),
C("Add 2 more robots, bringing us to 9.", S(10, 5), "10+2 != 9"),
]
