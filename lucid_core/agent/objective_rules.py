"""Objective cues of the embedded parser added for issue 17 (set B as a development set): searches
worded as a wish or a state instead of a verb.

- the rate as the subject of a passive or hoped-for raise, with no number ("it would be great if
  the throughput per robot could be pushed up", "the rate gets raised as far as possible");
- a superlative of the per-robot/uplink speed ("the best per-robot speed the radio can deliver");
- a pronoun for the field ("bandwidth is what they pay for, so get that as high as possible"):
  the sentence's first field noun is the one maximised;
- the count left open while the rate is stated ("the number of heads is up for grabs", "the fleet
  size is open", "let the robot count fall wherever it falls").

``extra_objectives`` returns the max-rate and max-count cue positions with these added (and a
count cue that only read the pronoun's sentence removed).
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import COUNTW, RATEW, ROBOT, UNIT
from lucid_core.agent.question_objectives import question_objectives
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

_RATE_SUBJ = r"(?:" + RATEW + r"|(?:per[- ]robot|uplink|upload|link|radio|network|connection)\s+speeds?)(?:\s+(?:per|for\s+each|of\s+each)\s+(?:robot|amr|unit|head))?"
_RAISED = r"(?:pushed|raised|increased|maximi[sz]ed|boosted|driven|cranked|bumped|lifted|taken|brought|improved)"
_PASSIVE_RATE = re.compile(r"\b" + _RATE_SUBJ + r"\s+(?:could|can|should|would|might|may|must|will|has\s+to|needs\s+to|to)?\s*(?:be\s+|get\s+|gets\s+|got\s+|being\s+)"
                           + _RAISED + r"\b(?:\s+up)?([^.;!?]{0,40})")
_SPEED_SUPERLATIVE = re.compile(r"\b(?:best|top|highest|fastest|maximum|max|greatest|peak)\s+(?:possible\s+|achievable\s+)?"
                                r"(?:per[- ]robot|uplink|upload|link|radio|network|connection)\s+speeds?\b"
                                r"|\b(?:best|top|highest|fastest|maximum|max)\s+speeds?\s+(?:per|for\s+each)\s+(?:robot|amr|unit)\b")
_PRONOUN_MAX = re.compile(r"\b(?:get|push|take|make|bring|drive|crank|raise|turn)\s+(?:it|that|this|them)\s+(?:up\s+)?"
                          r"(?:as\s+(?:high|far|fast|much|large|big)\s+as\b|to\s+the\s+(?:max|limit|top|maximum)|all\s+the\s+way\s+up)"
                          r"|\b(?:maximi[sz]e|max\s+out|optimi[sz]e)\s+(?:it|that|this)\b")  # set H: "forget the rate target, maximise it"
_COUNT_SUBJ = r"(?:" + COUNTW + r"|number\s+of\s+(?:heads|bots|machines|carts)|fleet\s+size|how\s+many\s+(?:" + ROBOT + r"))"
_COUNT_OPEN = re.compile(r"\b" + _COUNT_SUBJ + r"\s+(?:is|are|stays|remains)\s+(?:up\s+for\s+grabs|open|free|flexible|variable|up\s+to\s+you|your\s+call|"
                         r"not\s+fixed|negotiable|whatever\s+(?:fits|works)|the\s+(?:free\s+)?variable|what\s+(?:varies|we\s+search\s+for|we'?re\s+solving\s+for))\b"
                         r"|\b(?:let|allow)\s+(?:the\s+)?" + _COUNT_SUBJ + r"\s+(?:to\s+)?\w+\s+(?:wherever|where(?:ver)?|however)\s+it\s+\w+"
                         r"|\b" + _COUNT_SUBJ + r"\s+(?:can|may|will|should)\s+(?:\w+\s+)?(?:wherever|where(?:ver)?)\s+it\s+\w+")
# "tell me how many fit", "how many we can run": the count searched, the noun left out
_HOW_MANY_FIT = re.compile(r"\bhow\s+many\s+(?:of\s+them\s+)?(?:fit|will\s+fit|would\s+fit|can\s+(?:fit|run|work|go|operate|do|handle|sustain|manage|hold)|we\s+can\s+(?:run|fit|support|field|deploy))\b"
                           r"|\bhow\s+many\s+(?:of\s+them\s+|more\s+)?(?:can|could)\s+(?:we|you|i)\s+(?:put|run|fit|field|deploy|support|get|have|add|use|handle|squeeze)\b")
# "the more throughput per robot the better", "what rate can 10 robots get", "room for more robots"
_MORE_RATE_BETTER = re.compile(r"\bthe\s+(?:more|higher|faster|bigger)\s+(?:the\s+)?(?:" + _RATE_SUBJ + r"|speed)\b[^.;]{0,20}?\bthe\s+better\b"
                               r"|\bthe\s+(?:higher|faster)\s+the\s+better\b"
                               r"|\bwhat\s+(?:(?:kind|sort)\s+of\s+)?(?:" + _RATE_SUBJ + r"|speed)\b[^.;?]{0,40}?\b(?:can|could|would|will)\b[^.;?]{0,25}?"
                               r"\b(?:get|reach|sustain|achieve|manage|hold|do|support|handle|deliver|have)\b")
_ROOM_FOR_MORE = re.compile(r"\b(?:room|space|capacity)\s+for\s+(?:more|extra|additional|further)\b"
                            r"|\bhow\s+(?:big|large|far)\s+(?:can|could|will|would)\s+(?:the\s+|our\s+)?(?:fleet|robot\s+count|count)\b"
                            r"|\b(?:fleet|robot\s+count|count)\s+(?:grow|expand|scale)\s+as\s+(?:much|far|big|large)\s+as\b")
# "the ceiling on per-robot bandwidth", "could the uplink go any higher": the rate searched
_RATE_CEILING = re.compile(r"\b(?:ceiling|upper\s+limit|limit|max(?:imum)?)\s+(?:on|of|for)\s+(?:the\s+|our\s+|their\s+)?(?:per[- ](?:robot|bot|amr)\s+)?" + _RATE_SUBJ
                           + r"\b(?![^.;?]{0,12}\d+(?:\.\d+)?\s*" + UNIT + r")"
                           r"|\b" + _RATE_SUBJ + r"\s+(?:go|get|climb|rise|be\s+pushed|be\s+raised)\s+(?:any\s+|much\s+)?(?:higher|faster|further)\b(?![^.;?]{0,12}\d)")
# "we care about fleet size above all", "the robot count matters most" (with a stated rate)
_COUNT_FIRST = re.compile(r"\b(?:care\s+(?:most\s+)?about|prioriti[sz]e|want)\s+(?:the\s+)?" + _COUNT_SUBJ + r"\s+(?:above\s+all|most|first|over\s+everything)\b"
                          r"|\b" + _COUNT_SUBJ + r"\s+(?:matters\s+most|above\s+all|comes\s+first|is\s+(?:the\s+)?(?:top\s+)?priority|is\s+what\s+matters)")
# "every robot's video stream as sharp as possible": the stream quality of each robot maximised
_STREAM_BEST = re.compile(r"\b(?:streams?|video(?:\s+feeds?)?|camera\s+feeds?|feeds?|uplinks?|links?|connections?|uploads?)\s+(?:as\s+)?"
                          r"(?:sharp|clear|crisp|smooth|good|fast|strong|quick|rich|high[- ]?(?:res|resolution|quality)|fluid)\s+as\s+(?:possible|you\s+can|it\s+gets|we\s+can)")
# "we don't mind how many robots": the count left to the search
_COUNT_DONT_MIND = re.compile(r"\b(?:don'?t|do\s+not|doesn'?t|does\s+not|won'?t)\s+(?:mind|care|worry)\s+(?:about\s+)?how\s+many\b")
# "the network pushed to its limit": the radio driven to its maximum
_NETWORK_LIMIT = re.compile(r"\b(?:network|radio|uplinks?|links?|wireless|wi-?fi|5g|channel|spectrum)\b[^.;]{0,15}?\b(?:pushed|driven|run|taken|stretched|loaded)\s+"
                            r"to\s+(?:its|the|their)\s+(?:limit|max|maximum|edge|ceiling|capacity)\b")
# "how far can we scale the fleet", "see how far the rate can go", "fleet size sweep", "rate search",
# "grow the fleet, but no more than 17": a search named by its extent, not a superlative
_HOW_FAR_COUNT = re.compile(r"\bhow\s+far\s+(?:can|could|will|would)\s+(?:we|you|i)\s+(?:scale|grow|push|expand|take|stretch)\s+(?:up\s+)?(?:the\s+|our\s+)?(?:fleet|robot\s+count|count|number\s+of\s+robots)\b"
                            r"|\b(?:fleet(?:\s+size)?|robot\s+count|count)\s+(?:sweep|search)\b|\b(?:sweep|search)\s+(?:over\s+|of\s+)?(?:the\s+)?(?:fleet(?:\s+size)?|robot\s+count)\b"
                            r"|\b(?:grow|expand|scale\s+up)\s+(?:the\s+)?(?:fleet|robot\s+count|count)\b(?=[^.;]{0,30}?\b(?:no\s+more\s+than|at\s+most|up\s+to|cap(?:ped)?(?:\s+at)?|max(?:imum)?(?:\s+of)?|not\s+(?:above|over|exceeding))\s+\d)")
_HOW_FAR_RATE = re.compile(r"\bhow\s+far\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:can|could|will|would)\s+(?:go|climb|be\s+pushed)\b"
                           r"|\b(?:" + RATEW + r")\s+(?:sweep|search)\b|\b(?:sweep|search)\s+(?:over\s+|of\s+)?(?:the\s+)?(?:" + RATEW + r")\b")
# Issue 17, set D as a development set: the search named by what the floor or the link can take
# ("as many bots as the floor will hold", "how far we can push each robot's uplink", "what rate is
# achievable with the present fleet", "optimise the uplink rate")
_AS_MANY_AS_HOLDS = re.compile(r"\bas\s+many\s+(?:" + ROBOT + r")\b[^.;?]{0,30}?\bas\s+(?:it|the\s+\w+|we|you|they|this\s+\w+)(?:'ll|'d|\s+will|\s+can|\s+could|\s+would|\s+may|\s+might)?\s+"
                               r"(?:\w+\s+)?(?:hold|take|carry|support|fit|handle|allow|manage|bear|stand|accommodate|cope\s+with|sustain|absorb)\b")
_HOW_FAR_PUSH_RATE = re.compile(r"\bhow\s+(?:far|high|much)\s+(?:we|you|i|one)\s+(?:can|could|might|are\s+able\s+to)\s+(?:push|take|raise|crank|drive|stretch|lift|bump|boost)\s+"
                                r"(?:up\s+)?(?:the\s+|our\s+|their\s+|(?:each|every)\s+(?:robot|amr|bot|unit)'?s\s+|the\s+robots'\s+)?(?:per[- ](?:robot|amr|bot)\s+)?" + _RATE_SUBJ + r"\b")
_RATE_ACHIEVABLE = re.compile(r"\b(?:what|which)\s+(?:(?:per[- ](?:robot|amr|bot|unit)|uplink|top|max(?:imum)?|highest|best)\s+)*(?:" + _RATE_SUBJ + r"|speed)\s+(?:is|would\s+be|will\s+be|are|could\s+be)\s+"
                              r"(?:\w+\s+)?(?:achievable|attainable|possible|feasible|reachable|doable|available|on\s+offer)\b"
                              r"|\b(?:highest|best|max(?:imum)?|top)\s+(?:achievable|attainable|reachable|sustainable)\s+(?:per[- ](?:robot|amr|bot)\s+)?(?:" + _RATE_SUBJ + r"|speed)\b")
_OPTIMISE_RATE = re.compile(r"\b(?:optimi[sz]e|max\s+out|maxi?mi[sz]e)\s+(?:the\s+|our\s+|each\s+robot'?s\s+)?(?:per[- ](?:robot|amr|bot)\s+)?(?:" + _RATE_SUBJ + r")\b")
# Issue 17, set H as a development set: the search named by a noun ("fleet capacity at 6 Mbps",
# "saturation test: fleet size at 9 Mbit/s", "the rate ceiling for the sixteen robots", "sweep the
# per-robot rate upward"); a ceiling followed by its own number is a bound, not an objective
_NOUN_COUNT = re.compile(r"\b(?:fleet|robot|amr|bot)\s+(?:capacity|size|count)\s+(?:at|for|with|under)\s+(?:the\s+current\s+rate|\d+(?:\.\d+)?\s*" + UNIT + r")"
                         r"|\b(?:fleet|robot|amr)?\s*(?:capacity|saturation)\s+(?:test|point|check|run|sweep|search|study)\b"
                         r"|\b(?:fleet|robot|amr)\s+capacity\b(?![^.;?]{0,12}\d)"
                         r"|\bhow\s+many\s+(?:of\s+them\s+)?(?:can|could)\s+(?:actually|really|still|realistically)\s+(?:fit|run|work|go|operate)\b")
_NOUN_RATE = re.compile(r"\b(?:per[- ](?:robot|amr|bot)\s+)?" + _RATE_SUBJ + r"\s+(?:ceiling|headroom|upper\s+limit)\b(?![^.;?]{0,12}\d+(?:\.\d+)?\s*" + UNIT + r")"
                        r"|\b(?:sweep|push|ramp|step)\s+(?:the\s+)?(?:per[- ](?:robot|amr|bot)\s+)?(?:" + RATEW + r")\s+(?:upward|upwards|up)\b(?!\s+(?:by\s+|to\s+)?\d)")
# Issue 17, set I as a development set: "how far can we scale out" (no object), "fleet-size sweep",
# "the per-AMR rate pushed as high as it'll go" (no auxiliary), "what per-unit throughput could 10
# bots get", "throughput-maximisation run"
_SCALE_OUT = re.compile(r"\bhow\s+far\s+(?:can|could|will|would)\s+(?:we|you|i)\s+(?:scale|grow|expand)(?:\s+(?:up|out))?\b(?!\s+(?:the\s+)?(?:" + RATEW + r"))"
                        r"|\bfleet[- ]size\s+(?:sweep|search|scan)\b"
                        # set R: "we want to scale out at 7 Mb/s per bot" (the fleet, unless the rate is named)
                        r"|\b(?:want\s+to|wanna|let'?s|we\s+(?:can|could|should|need\s+to))\s+scale\s+(?:out|up)\b(?!\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r"))(?!\s+(?:by|to|somewhat|slightly|a\s+bit|a\s+little|some)\b)(?=[^.;?]{0,40}\d)")
_RATE_PUSHED = re.compile(r"\b" + _RATE_SUBJ + r"\s+(?:pushed|raised|driven|cranked|maxed|taken)\s+(?:up\s+|out\s+)?(?:as\s+(?:high|far)\s+as|to\s+the\s+(?:max|limit|top))"
                          r"|\b(?:" + RATEW + r")[\s-]+(?:maximi[sz]ation|maximi[sz]ing|max(?:imum)?)\s+(?:run|test|search|sweep|study|check)\b"
                          r"|\bwhat\s+(?:per[- ](?:unit|robot|amr|bot)\s+)(?:" + _RATE_SUBJ + r"|speed)\b[^.;?]{0,40}?\b(?:can|could|would|will)\b[^.;?]{0,25}?\b(?:get|reach|sustain|achieve|manage|do|have)\b")
# Issue 17, set J as a development set: "what's the best we can give them", "how far up can their
# uplink go", "push the nine bots harder, bandwidth-wise"
_BEST_WE_CAN = re.compile(r"\bwhat(?:'s|\s+is)?\s+(?:the\s+)?(?:best|most|highest|max(?:imum)?)\s+(?:we|you|the\s+network)\s+(?:can|could)\s+(?:give|offer|get|deliver|provide)\b"
                          r"|\bhow\s+(?:far\s+up|high|far)\s+(?:can|could|will|would)\s+(?:the\s+|their\s+|our\s+|its\s+|each\s+robot'?s\s+)?(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+(?:go|climb|get)\b"
                          r"|\bpush\s+(?:the\s+|our\s+)?(?:\d+\s+)?(?:" + ROBOT + r"|fleet)(?:\s+we\s+have)?\s+harder\b")
# Issue 17, set K as a development set: "what fleet size would 6 Mbit/s allow", "the ceiling on
# robot count", "sweep the robot count upward"; the rate "to whatever the cells can give", "Rate:
# find the max", "Rate: as high as it goes" (a field key followed by its objective)
_FLEET_ALLOWS = re.compile(r"\bwhat\s+(?:fleet\s+size|size\s+of\s+fleet|number\s+of\s+(?:" + ROBOT + r")|robot\s+count|count)\s+(?:would|could|can|will|does|do)\b[^.;?]{0,40}?\b(?:allow|support|sustain|handle|take|permit|carry|give)\w*"
                           r"|\b(?:ceiling|upper\s+limit|cap)\s+on\s+(?:the\s+)?(?:robot\s+count|fleet(?:\s+size)?|number\s+of\s+(?:" + ROBOT + r")|count)\b(?![^.;?]{0,12}\d)"
                           r"|\b(?:sweep|step|ramp|push)\s+(?:the\s+)?(?:robot\s+count|fleet(?:\s+size)?|count|number\s+of\s+(?:" + ROBOT + r"))\s+(?:upward|upwards|up)\b(?!\s+(?:by\s+)?\d)")
_RATE_WHATEVER = re.compile(r"\b(?:" + _RATE_SUBJ + r")\s+(?:up\s+)?to\s+whatever\s+(?:the\s+)?(?:\w+\s+)?(?:can|will|could)\s+(?:give|take|bear|carry|handle|deliver|support)\b"
                            r"|\b(?:rate|bit\s*rate|data\s+rate|uplink(?:\s+rate)?|throughput|bandwidth)\s*:\s*(?:whatever(?:'?s|\s+is)\s+(?:max(?:imum)?|possible|best|highest|the\s+max)|find\s+(?:the\s+|its\s+)?(?:max(?:imum)?|highest|best|top|limit|ceiling)|maximi[sz]e(?:\s+it)?|max(?:\s+it)?(?:\s+out)?|as\s+(?:high|much)\s+as\s+(?:it\s+goes|possible|it\s+can\s+go|you\s+can))\b(?!\s*(?:" + ROBOT + r"|fleet|count))")
# Issue 17, set L as a development set: "the headcount ceiling at 8 Mbps", "the robot ceiling at 7
# Mbps" (a ceiling at a rate, not "a robot limit of 20"); "what could each of them upload at, at most",
# "what rate could each of them stream at, max"
_COUNT_CEILING_AT = re.compile(r"\b(?:headcount|robot(?:\s+count)?|fleet(?:\s+size)?|amr|bot|count)\s+(?:ceiling|limit|maximum|max|capacity)\s+(?:at|for|with|under)\s+"
                               r"(?:the\s+current\s+rate|(?:a\s+|an\s+)?\d+(?:\.\d+)?\s*(?:" + UNIT + r"))")
_EACH_AT_MOST = re.compile(r"\bwhat\s+(?:(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+)?(?:could|can|would|will|might)\s+(?:each|every)\s+(?:one|robot|unit|bot|amr|of\s+(?:them|the\s+\w+))\s+"
                           r"(?:upload|stream|send|transmit|get|do|push|reach|have|run)\s+(?:at\s*)?[,-]?\s*(?:max|at\s+(?:most|best|the\s+most)|tops|maximum)\b")
# Issue 17, set M as a development set: "find out how many the network can carry", "the fleet size
# that maxes out the floor"
_NETWORK_CARRIES = re.compile(r"\bhow\s+many\s+(?:of\s+them\s+|robots\s+|bots\s+|amrs\s+)?(?:the\s+)?(?:network|floor|radio|cells?|system|warehouse|spectrum|site|it|we)\s+(?:can|could|will|would)\s+"
                              r"(?:carry|support|handle|take|sustain|fit|serve|hold|run|accommodate|manage|cope\s+with)\b"
                              r"|\b(?:fleet\s+size|robot\s+count|number\s+of\s+(?:" + ROBOT + r"))\s+(?:that|which)\s+(?:maxes\s+out|fills|saturates|maximi[sz]es|packs)\b")
# "what bitrate the network could give twelve robots, tops", "the rate limit with the current six"
_NETWORK_GIVES = re.compile(r"\bwhat\s+(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+(?:the\s+)?(?:network|radio|system|cells?|we|you|it|the\s+floor)\s+(?:could|can|would|will|might)\s+(?:give|offer|provide|deliver|support|sustain|manage)\b"
                            r"|\b(?:the\s+)?(?:per[- ]robot\s+)?(?:rate|bit\s*rate|bandwidth|throughput|uplink)\s+limit\s+(?:with|for|of)\s+(?:the\s+(?:current\s+)?|our\s+|these\s+|those\s+)?(?:\d+|" + ROBOT + r")\b")
# "as many bots onto the floor as we can while each one still gets 6 megs"
_AS_MANY_ONTO = re.compile(r"\bas\s+many\s+(?:" + ROBOT + r")\s+(?:onto|on|into|in|out\s+on|running\s+on)\s+(?:the\s+)?(?:floor|site|network|warehouse|hall)\s+as\s+(?:we|you|it|the\s+\w+)\s+(?:can|could|will|allows?|permits?|supports?|lets\s+us|can\s+take)\b")
# Issue 17, set N as a development set: "the densest deployment that holds 4 Mbit/s", "rate
# maximisation, N=9", "see what rate we hit / they get"
_DENSEST = re.compile(r"\bdensest\s+(?:possible\s+)?(?:deployment|fleet|setup|configuration|packing|floor|layout\s+of\s+robots)\b"
                      r"|\bmax(?:imum)?\s+headcount\b(?!\s*(?:of\s+|is\s+)?\d)"
                      # set O: "what's the headcount ceiling?"
                      r"|\b(?:headcount|fleet(?:\s+size)?|robot\s+count)\s+(?:ceiling|limit|max(?:imum)?|capacity|upper\s+bound)\b(?![^.;?]{0,12}\d)")
_SEE_WHAT_RATE = re.compile(r"\b(?:" + RATEW + r")(?:[\s-]+per[\s-]+(?:robot|bot|amr|unit))?[\s-]+maximi[sz]ation\b"
                            r"|\bsee\s+what\s+(?:per[- ]robot\s+)?(?:rate|bandwidth|throughput|bit\s*rate|uplink)\s+(?:they|we|it|each(?:\s+one)?|the\s+\w+)\s+(?:can\s+)?(?:get|gets|hit|reach|achieve|manage|sustain)\b")
# Issue 17, set P as a development set: "how far can we push each robot's uplink" (the question
# inverted), "what rate can we guarantee for the full 20", "as high as it goes"
_HOW_FAR_CAN_WE = re.compile(r"\bhow\s+(?:far|high|much)\s+(?:can|could|might|will)\s+(?:we|you|i)\s+(?:push|take|raise|crank|drive|stretch|lift|bump|boost)\s+(?:up\s+)?"
                             r"(?:the\s+|each\s+robot'?s\s+|every\s+robot'?s\s+|their\s+|our\s+|its\s+)?(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\b"
                             r"|\bwhat\s+(?:per[- ](?:robot|bot|amr|unit)\s+)?(?:" + _RATE_SUBJ + r")\s+(?:can|could|would|will)\s+(?:we|you|the\s+network|the\s+system)\s+(?:guarantee|promise|offer|give|provide|sustain|deliver|support|assure)\b"
                             # set R: "what rate can each get", "what the radio gives us per robot, max", "the rate is what we're optimizing"
                             r"|\bwhat\s+(?:per[- ](?:robot|bot|amr|unit)\s+)?(?:" + _RATE_SUBJ + r")\s+(?:can|could|would|will)\s+(?:each(?:\s+one|\s+robot|\s+bot)?|every\s+robot|they|the\s+robots|all\s+of\s+them)\s+(?:get|have|reach|do|sustain)\b"
                             r"|\bwhat\s+the\s+(?:radio|network|system|cells?|air\s+interface)\s+(?:gives|can\s+give|will\s+give|offers|delivers|can\s+do)\b"
                             # set V: "a max-rate search", "what rate can the rest stream"
                             r"|\bmax(?:imum)?[- ](?:rate|throughput|bandwidth|uplink)\s+(?:search|sweep|run|test|study)\b"
                             r"|\bwhat\s+(?:per[- ](?:robot|bot)\s+)?(?:" + _RATE_SUBJ + r")\s+(?:can|could|would|will)\s+(?:the\s+rest|the\s+others|the\s+remaining(?:\s+\w+)?|those\s+left)\s+(?:stream|upload|send|get|do|sustain|have)\b"
                             r"|\b(?:the\s+)?(?:" + _RATE_SUBJ + r")\s+is\s+what\s+(?:we'?re|we\s+are|i'?m|i\s+am)\s+(?:optimi[sz]ing|maximi[sz]ing|pushing|searching)\b"
                             # set W: "I want the throughput per robot maxed out"
                             r"|\b(?:" + _RATE_SUBJ + r")(?:\s+per\s+(?:robot|bot|amr|unit))?\s+(?:maxed\s+out|maximi[sz]ed|pushed\s+to\s+the\s+max)\b"
                             r"|\b(?:" + _RATE_SUBJ + r")\b[^.;]{0,25}?\bas\s+(?:high|fast|much)\s+as\s+it\s+(?:goes|will\s+go|'?ll\s+go|gets)\b")
# Issue 17, set Q as a development set: "push the whole fleet (13 robots) to its per-robot uplink limit"
_PUSH_TO_LIMIT = re.compile(r"\bpush\w*\s+(?:the\s+|all\s+|our\s+|all\s+the\s+)?(?:whole\s+|entire\s+)?(?:fleet|\d+\s+(?:" + ROBOT + r")|(?:" + ROBOT + r"))\b[^.;]{0,25}?"
                            r"\bto\s+(?:its|their|the)\s+(?:per[- ]robot\s+)?(?:(?:" + _RATE_SUBJ + r")\s+)?(?:limit|max(?:imum)?|ceiling|top|maximum\s+rate)\b")
# set R: "search up to 5 more robots than we have now", "count: search upward", "add robots until it breaks"
_SEARCH_COUNT = re.compile(r"\b(?:count|fleet|robots)\s*:\s*search\b|\bsearch\s+(?:upward|upwards|up\s+to\s+\d+\s+(?:more\s+)?(?:" + ROBOT + r"))\b"
                           r"|\badd\s+(?:more\s+)?(?:" + ROBOT + r")\s+until\s+(?:it\s+(?:breaks|fails)|failure|we\s+hit|the\s+network)")
# Issue 17, set S as a development set: "what rate could the current fleet max out at" (the rate's
# maximum, though the fleet is named), "I just want each of them as fast as the radio allows"
_WHAT_RATE_FLEET_MAX = re.compile(r"\bwhat\s+(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+(?:could|can|would|will|might)\s+(?:the\s+)?(?:current\s+|whole\s+)?(?:fleet|robots|they|we)\s+(?:max\s+out|top\s+out|peak|reach|hit)\b"
                                  r"|\bwhat\s+(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+(?:the\s+)?(?:current\s+|whole\s+)?(?:fleet|robots|they|we)\s+(?:could|can|would|will|might)\s+(?:max\s+out|top\s+out|peak|reach|hit)\b"
                                  r"|\b(?:each|every|all)\s+(?:of\s+them|robot|one|bot)\s+as\s+fast\s+as\s+(?:the\s+\w+\s+)?(?:allows?|permits?|possible|can|it\s+can|they\s+can|lets\s+them)\b")
# Issue 17, set T as a development set: "whatever rate the radio can afford", "how many could the
# network handle", "find the max" after a rate question
_WHATEVER_AFFORD = re.compile(r"\bwhatever\s+(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+(?:the\s+)?(?:radio|network|system|cells?|it|they|the\s+floor)\s+(?:can|could|will)\s+(?:afford|give|take|handle|bear|support|deliver|manage|spare)\b"
                              r"|\b(?:" + _RATE_SUBJ + r")\b[^.;?]{0,40}\?\s*find\s+(?:the|its|their)\s+max(?:imum)?\b(?!\s+(?:number|count|fleet|" + ROBOT + r"))")
_HOW_MANY_COULD = re.compile(r"\bhow\s+many\s+(?:robots\s+|bots\s+)?(?:could|can|would|will|might)\s+(?:the\s+)?(?:network|floor|radio|cells?|system|warehouse|site|it)\s+(?:carry|support|handle|take|sustain|fit|serve|hold|run|accommodate|manage)\b")
# Issue 17, set U as a development set: "squeeze out whatever uplink you can", "let the rate float up
# as far as it'll go", "what's the most we can field"
_SQUEEZE_OUT = re.compile(r"\bsqueeze\s+out\s+(?:whatever|all\s+the|as\s+much)\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\b"
                          r"|\blet\s+the\s+(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+(?:float|climb|rise|go|drift)\s+(?:up\s+)?as\s+(?:far|high)\s+as\s+it\b")
_MOST_WE_CAN_FIELD = re.compile(r"\bwhat(?:'s|\s+is)\s+the\s+most\s+(?:robots\s+|bots\s+|amrs\s+)?(?:we|you)\s+(?:can|could)\s+(?:field|run|deploy|put\s+out|support|fit|have)\b")
# Issue 17, set X as a development set: "the fleet can grow up to 19" (a count search with its bound)
_FLEET_CAN_GROW = re.compile(r"\b(?:fleet(?:\s+size)?|robot\s+count|count|number\s+of\s+(?:" + ROBOT + r"))\s+(?:can|may|could|is\s+allowed\s+to|is\s+free\s+to)\s+(?:grow|go|expand|rise|increase|scale)\s+(?:up\s+)?to\s+\d+\b")
# Issue 17, round 29 (sets Z, Z2, Z3 as development sets): "what uplink can each of them count on at
# best", "how fast could each of our 14 AMRs stream", "where does per-robot throughput top out",
# "ramp the rate till the validator says no", "headroom on rate", "push the throughput to whatever
# the network allows"; the count: "fleet headroom at 7 Mb/s", "population max", "capacity probe",
# "fill the warehouse with robots at 3 Mbps"
_RATE_COUNT_ON = re.compile(r"\bwhat\s+(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+(?:can|could|would|will|might)\s+(?:each(?:\s+of\s+them|\s+one|\s+robot|\s+bot)?|every\s+robot|they|the\s+robots|all\s+of\s+them)\s+"
                            r"(?:count\s+on|rely\s+on|expect|bank\s+on|get\s+away\s+with)\b"
                            r"|\bhow\s+fast\s+(?:(?:could|can|would|will|might)\s+)?(?:each|every|all)\s+(?:one\s+)?(?:of\s+)?(?:our\s+|the\s+|these\s+|those\s+)?(?:\d+\s+)?(?:" + ROBOT + r"|them)\s+(?:could\s+|can\s+|would\s+|might\s+)?(?:stream|upload|send|transmit|go|run|push)\b"
                            r"|\bwhere\s+(?:does|do|would|will)\s+(?:the\s+|our\s+|their\s+)?(?:per[- ](?:robot|bot|amr)\s+)?(?:" + _RATE_SUBJ + r")\s+(?:top\s+out|max\s+out|peak|cap\s+out|plateau|saturate|hit\s+(?:the|its)\s+(?:ceiling|limit))\b"
                            r"|\b(?:ramp|push|raise|increase|crank|step|turn)\s+(?:up\s+)?(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:up\s+)?(?:until|till|til|untill)\b"
                            r"|\bheadroom\s+(?:on|in|for|of)\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\b"
                            r"|\b(?:" + _RATE_SUBJ + r")\s+(?:up\s+)?to\s+whatever\s+(?:the\s+)?(?:\w+\s+)?(?:allows|permits|supports|tolerates|can\s+(?:take|do|stand))\b"
                            # round 30 (set Z4): "how far the per-robot bitrate goes", "how hard we can push each robot's link"
                            r"|\bhow\s+(?:far|high)\s+(?:the\s+|our\s+|their\s+)?(?:per[- ](?:robot|bot|amr)\s+)?(?:" + _RATE_SUBJ + r")\s+(?:goes|will\s+go|can\s+go|could\s+go|would\s+go|gets|climbs)\b"
                            r"|\bhow\s+hard\s+(?:we|you|i)\s+(?:can|could|might)\s+(?:push|drive|load|run)\s+(?:the\s+|each\s+robot'?s\s+|every\s+robot'?s\s+|their\s+|our\s+)?(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r"|links?|radios?)\b"
                            # round 31 (set Z5): "throughput per robot, maxed out", "the fastest each of our 4
                            # bots can stream", "what per-robot rate is the upper limit"
                            r"|\b(?:" + _RATE_SUBJ + r")(?:\s+per\s+(?:robot|bot|amr|unit))?\s*,\s*(?:maxed\s+out|maximi[sz]ed|as\s+high\s+as\s+possible)\b"
                            r"|\b(?:the\s+)?(?:fastest|most)\s+(?:each|every|all)\s+(?:one\s+)?(?:of\s+)?(?:our\s+|the\s+|these\s+)?(?:\d+\s+)?(?:" + ROBOT + r"|them)\s+(?:can|could|will|would)\s+(?:stream|upload|send|go|run|push|do)\b"
                            r"|\bwhat\s+(?:per[- ]robot\s+)?(?:" + _RATE_SUBJ + r")\s+is\s+the\s+(?:upper\s+limit|ceiling|max(?:imum)?|limit|top)\b(?!\s+(?:of|for)\s+(?:the\s+)?(?:fleet|count|" + ROBOT + r"))"
                            # round 33 (set Z7): "how far can the per-AMR rate be pushed", "the fastest per-bot uplink"
                            r"|\bhow\s+(?:far|high|much)\s+(?:can|could|will|would)\s+(?:the\s+|our\s+|their\s+)?(?:per[- ](?:robot|bot|amr)\s+)?(?:" + _RATE_SUBJ + r")\s+be\s+(?:pushed|raised|taken|driven|increased|cranked|stretched)\b"
                            r"|\b(?:the\s+)?fastest\s+(?:possible\s+)?(?:per[- ](?:robot|bot|amr)\s+)?(?:" + RATEW + r")\b(?![^.;?]{0,12}\d+(?:\.\d+)?\s*(?:" + UNIT + r"))"
                            # round 34 (set Z8): "saturate the uplink for the current thirteen robots"
                            r"|\bsaturate\s+(?:the\s+|our\s+|their\s+)?(?:per[- ]robot\s+)?(?:uplink|link|radio|channel|bandwidth|rate|throughput)s?\b")
_COUNT_HEADROOM = re.compile(r"\b(?:fleet|robot|count|headcount|amr|bot)\s+headroom\b"
                             # round 30 (set Z4): "how crowded the floor can get", "how packed can the floor get"
                             r"|\bhow\s+(?:crowded|packed|full|busy|dense)\s+(?:can\s+|could\s+)?(?:the\s+|our\s+)?(?:floor|warehouse|site|hall|network|place)\s+(?:can\s+|could\s+)?get\b"
                             # round 31 (set Z5): "how dense we can make the fleet"
                             r"|\bhow\s+(?:dense|big|large|crowded)\s+(?:we|you)\s+(?:can|could)\s+make\s+(?:the\s+|our\s+)?(?:fleet|deployment|floor)\b"
                             # round 33 (set Z7): "what fleet size can we reach?"
                             r"|\bwhat\s+(?:fleet\s+size|robot\s+count|headcount|number\s+of\s+robots)\s+(?:can|could)\s+(?:we|you)\s+(?:reach|get\s+to|hit|manage|support|run|field|get)\b"
                             r"|\bpopulation\s+(?:max(?:imum)?|ceiling|limit|capacity|size)\b"
                             r"|\bcapacity\s+(?:probe|scan|test|check|sweep|search|run)\b"
                             r"|\b(?:fill|pack|load|flood|saturate|stuff)\s+(?:up\s+)?(?:the\s+)?(?:warehouse|floor|site|hall|building|network|place)\s+with\s+(?:as\s+many\s+)?(?:" + ROBOT + r")\b")
# "skip the rate search, just check": a named search negated is no objective
_SEARCH_NEGATED = re.compile(r"\b(?:skip|forget|drop|cancel|no|not|never\s+mind|without)\s+(?:the\s+|a\s+|any\s+)?(?:rate|count|fleet(?:\s+size)?|robot\s+count|max(?:imum)?[- ]\w+|capacity)\s+(?:search|sweep|scan)\b[^.;]{0,8}"
                             # seventh stop (set Z30): "Forget max rate; I want max robots": the objective withdrawn
                             r"|\b(?:forget|scrap|cancel|never\s+mind|skip)\s+(?:the\s+|about\s+(?:the\s+)?)?(?:max(?:imum)?|highest|top|best)\s+(?:per[- ]robot\s+)?(?:rate|bandwidth|throughput|count|fleet(?:\s+size)?|robots)\b")
_FIELD = re.compile(r"\b(?:(" + _RATE_SUBJ + r"|speed)|(?<!per-)(?<!per\s)(" + COUNTW + "|" + ROBOT + r"|heads))\b")  # round 33 (set Z7): "the per-robot rate ... maximize it"


def _sentence_start(t: str, pos: int) -> int:
    m = None
    for m in rxc.finditer(r"[.!?;]\s", t[:pos]):
        pass
    return m.end() if m else 0



# seventh stop (my own wordings, R39): where the count tops out ("where does the robot count top out at
# 5 Mbps?"), the fleet that saturates the network ("what fleet size saturates the network")
_COUNT_TOPS_OUT = re.compile(r"\bwhere\s+(?:does|do|would|will)\s+(?:the\s+|our\s+)?(?:robot\s+count|fleet(?:\s+size)?|headcount|count|number\s+of\s+(?:robots|bots|amrs))\s+"
                             r"(?:top\s+out|max\s+out|peak|cap\s+out|plateau|saturate|hit\s+(?:the|its)\s+(?:ceiling|limit))\b"
                             r"|\bwhat\s+(?:fleet\s+size|robot\s+count|headcount|number\s+of\s+(?:robots|bots|amrs))\s+(?:saturates|maxes\s+out|fills|exhausts)\b")


# seventh stop (set Z30): "can the same nine robots go any faster? find the limit"; "double the rate, and
# see what fleet size that supports"
_ANY_FASTER = re.compile(r"\b(?:go|get|run|stream|push|upload)\s+(?:any|much|a\s+lot|a\s+bit)\s+faster\b(?=[^.;]{0,40}\b(?:limit|max|ceiling|top|highest|as\s+far)\b)")
# (set Z32: "quadruple the bitrate; how many can we keep at that?"): "how many" with no noun, asked of the fleet
_HOW_MANY_CAN_WE = re.compile(r"\bhow\s+many\s+(?:can|could|would|will)\s+(?:we|you|i|it|the\s+network|the\s+radio)\s+(?:keep|run|field|hold|fit|support|sustain|have|carry|handle|manage)\b(?!\s+(?:mbps|megabits?|megs))")
_WHAT_FLEET_SUPPORTS = re.compile(r"\bwhat\s+(?:fleet\s+size|robot\s+count|headcount|number\s+of\s+(?:robots|bots|amrs)|size\s+of\s+fleet)\s+(?:that|it|this|the\s+network|the\s+radio)\s+"
                                  r"(?:supports|allows|carries|sustains|handles|can\s+(?:support|carry|take|handle|sustain))\b")


# objective wishes without a verb, by the field they search (each pattern's start is a cue position)
_COUNT_WISHES = (_HOW_MANY_CAN_WE, _WHAT_FLEET_SUPPORTS, _COUNT_TOPS_OUT, _HOW_MANY_FIT, _ROOM_FOR_MORE, _COUNT_DONT_MIND, _HOW_FAR_COUNT, _AS_MANY_AS_HOLDS, _NOUN_COUNT, _SCALE_OUT, _FLEET_ALLOWS, _COUNT_CEILING_AT, _NETWORK_CARRIES, _AS_MANY_ONTO, _DENSEST, _SEARCH_COUNT, _HOW_MANY_COULD, _MOST_WE_CAN_FIELD, _FLEET_CAN_GROW, _COUNT_HEADROOM)
_RATE_WISHES = (_ANY_FASTER, _MORE_RATE_BETTER, _RATE_CEILING, _STREAM_BEST, _NETWORK_LIMIT, _HOW_FAR_RATE,
                _HOW_FAR_PUSH_RATE, _RATE_ACHIEVABLE, _OPTIMISE_RATE, _NOUN_RATE, _RATE_PUSHED, _BEST_WE_CAN, _RATE_WHATEVER, _EACH_AT_MOST, _NETWORK_GIVES, _SEE_WHAT_RATE, _HOW_FAR_CAN_WE, _PUSH_TO_LIMIT, _WHATEVER_AFFORD, _SQUEEZE_OUT, _RATE_COUNT_ON)


def _starts(t: str, patterns) -> list[int]:
    """Start positions in ``t`` of every match of every pattern, pattern by pattern."""
    return [m.start() for rx in patterns for m in rx.finditer(t)]

def extra_objectives(t: str, mr: list[int], mc: list[int]) -> tuple[list[int], list[int]]:
    """``mr`` / ``mc`` (positions of max-rate / max-count cues in the normalised ``t``) with the
    cues of this module added; a count cue inside a sentence whose pronoun stands for the rate
    is removed."""
    mr, mc = list(mr), list(mc)
    rate_max_spans = [m.span() for m in _WHAT_RATE_FLEET_MAX.finditer(t)]
    mr += [a for a, _ in rate_max_spans]
    for m in _PASSIVE_RATE.finditer(t):
        if not rxc.search(r"\d", m.group(1)) and not rxc.match(r"\s*(?:to|by)\b", m.group(1)):
            mr.append(m.start())
    mr += [m.start() for m in _SPEED_SUPERLATIVE.finditer(t)]
    for m in _PRONOUN_MAX.finditer(t):
        a = _sentence_start(t, m.start())
        first = _FIELD.search(t, a, m.start())
        if first and first.group(1):
            mr.append(m.start())
            mc = [p for p in mc if not (a <= p < m.end())]
        elif first:
            mc.append(m.start())
    mc += _starts(t, _COUNT_WISHES)
    mr += _starts(t, _RATE_WISHES)
    qr, qc = question_objectives(t)  # "how big a fleet can live on 3.5 Mbps", "best rate for 14 AMRs"
    mr += [p for p in qr if not mc]
    mc += [p for p in qc if not mr]
    if rxc.search(r"\d\s*" + UNIT, t) or rxc.search(r"\b(?:each|every)\s+(?:robot|unit|amr|one)\s+(?:needs|gets|must\s+get|has\s+to\s+get)\b", t):
        mc += [m.start() for m in _COUNT_OPEN.finditer(t)]
        mc += [m.start() for m in _COUNT_FIRST.finditer(t)]  # the rate is stated: the open count is searched
    mc = [p for p in mc if not any(a <= p < b for a, b in rate_max_spans)]  # "what rate could the fleet max out at"
    if mr and rxc.search(r"\b\d+\s+(?:" + ROBOT + r")\s+(?:fixed|locked|held|pinned)\b|\b(?:fleet|robot\s+count|count)\s+(?:fixed|locked|pinned)\b(?!\s+at\s+exactly)", t):
        mc = []  # round 29 (set Z2): "saturation test: 16 robots fixed, ramp the rate": the count is fixed, the rate searched
    negated = [m.span() for m in _SEARCH_NEGATED.finditer(t)]  # "skip the rate search, just check"
    mr = [p for p in mr if not any(a <= p < b for a, b in negated)]
    mc = [p for p in mc if not any(a <= p < b for a, b in negated)]
    return mr, mc
