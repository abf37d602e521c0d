#pragma once
/// \file
/// The translator's language as data: the words and phrases each part of the grammar
/// (clauses.hpp) accepts, and the filler normalise.hpp drops. `phrasings()` writes the list of
/// phrasings a refusal and `vernacopter translate --help` print from these same tables, so
/// what the grammar reads and what it says it reads cannot drift apart.
///
/// Phrases are lower-case words separated by single spaces, after normalising: contractions
/// are spelled out ("do not", "can not"), so no entry holds an apostrophe.

#include <array>
#include <string>
#include <string_view>
#include <utility>

namespace vernacopter::translate::lexicon {

using sv = std::string_view;

/// Contractions that the generic rules of normalise.hpp ("n't", "'s", "'ll", "'re", "'ve")
/// do not spell out right, or that people write without the apostrophe.
inline constexpr std::pair<sv, sv> contractions[] = {{"teh", "the"},
                                                     {"hte", "the"},
                                                     {"its", "it is"},
                                                     {"can't", "can not"},
                                                     {"cannot", "can not"},
                                                     {"cant", "can not"},
                                                     {"won't", "will not"},
                                                     {"wont", "will not"},
                                                     {"don't", "do not"},
                                                     {"dont", "do not"},
                                                     {"doesnt", "does not"},
                                                     {"didnt", "did not"},
                                                     {"shouldnt", "should not"},
                                                     {"mustnt", "must not"},
                                                     {"isnt", "is not"},
                                                     {"arent", "are not"},
                                                     {"i'd", "i would"},
                                                     {"you'd", "you would"},
                                                     {"i'm", "i am"},
                                                     {"let's", "let us"},
                                                     {"it's", "it is"},
                                                     {"that's", "that is"},
                                                     {"thats", "that is"},
                                                     {"there's", "there is"},
                                                     {"here's", "here is"},
                                                     {"heres", "here is"},
                                                     {"youre", "you are"},
                                                     {"youve", "you have"},
                                                     {"youll", "you will"},
                                                     {"ive", "i have"},
                                                     {"u", "you"},
                                                     {"ur", "your"},
                                                     {"goto", "go to"},
                                                     {"thru", "through"},
                                                     // a terse writer's abbreviations
                                                     {"b4", "before"},
                                                     {"bfr", "before"},
                                                     {"untill", "until"},
                                                     {"til", "till"},
                                                     {"o'clock", "o'clock"}};

/// Remarks that carry no meaning at the end of a clause ("any spot in X will do"), dropped
/// only there (so "it is fine to use the door" keeps its words).
inline constexpr sv closing_filler[] = {"will do",
                                        "is fine",
                                        "is ok",
                                        "would be great",
                                        "is good",
                                        "works",
                                        "is enough",
                                        "whichever",
                                        "either",
                                        "either one",
                                        "either way",
                                        "whichever one",
                                        "either is fine",
                                        "either one is fine",
                                        "either is ok",
                                        "either will do",
                                        "either one will do",
                                        "either works",
                                        "that is all",
                                        "that is it",
                                        "nothing else",
                                        "go to one",
                                        "pick one",
                                        "just one",
                                        "both",
                                        "both of them",
                                        "all of them",
                                        "each of them",
                                        "off you go",
                                        "any is fine",
                                        "whichever is fine",
                                        "any one will do",
                                        "though",
                                        "whichever you can reach",
                                        "whichever you can get to",
                                        "whichever is reachable",
                                        "what it does",
                                        "what you do",
                                        "one of them is enough",
                                        "one of them",
                                        "one is enough",
                                        "one of them will do"};
/// Words and phrases that carry no meaning for the drone, dropped wherever they stand.
inline constexpr sv filler[] = {
    "whichever is easier", "whichever you like", "your choice", "whichever you prefer",
    "it does not matter which", "does not matter which", "no matter which", "it does not matter",
    "does not matter", "if you can", "if possible", "for me", "please", "kindly", "pls", "plz",
    "just", "simply", "ok", "okay", "hey", "hi", "hello", "alright", "go ahead and",
    "here is the plan", "here is what to do", "the plan is", "the plan is to",
    "what i need you to do is", "what i want you to do is", "what you need to do is",
    "what you have to do is", "all you have to do is", "ok so", "okay so", "so basically",
    "basically", "i want you to", "i would like you to", "i need you to", "i want the drone to",
    "i would like the drone to", "i need the drone to", "you need to", "you have to", "you must",
    "you should", "you will", "you are to", "the drone should", "the drone must", "the drone will",
    "the drone needs to", "the drone has to", "the drone is to", "the robot should",
    "the robot must", "the robot will", "the robot needs to", "the robot has to",
    "the quadcopter should", "the uav should", "the drone shall", "drone should", "drone must",
    "it should", "it must", "we need to", "we want to", "we will", "let us", "make sure to",
    "make sure that you", "make sure you", "make sure that the drone", "make sure the drone",
    "be sure to", "try to", "your task is to", "your job is to", "the task is to",
    "the mission is to", "the goal is to", "must", "should", "shall", "needs to", "need to",
    "has to", "have to", "thanks", "thank you", "thx", "then please", "also", "as well", "too",
    "now", "right away", "immediately",
    // leave to choose (haste is no filler: no spec says it)
    "your pick", "your call", "up to you", "it is up to you", "you pick", "you choose",
    "dealers choice",
    // haste left open, and what only needs doing ("you only need to come within 50 cm")
    "take your time", "no rush", "no hurry", "there is no rush", "in your own time",
    "you only need to", "you only have to", "the drone only needs to", "all you need to do is",
    // a wish that is the ask ("it would be great if it never hit X"): what follows is read
    "it would be great if it", "it would be great if you", "it would be nice if it",
    "it would be nice if you", "it would be good if it", "it would be good if you",
    "i would appreciate it if you", "i would appreciate it if it", "it would help if you",
    "ideally it", "ideally you", "ideally",
    // a choice or an order left open, said again ("X or Y, do not care which")
    "do not care which", "i do not care which", "i do not mind which", "do not mind which",
    "whichever is closer", "whichever is nearer", "whichever is closest", "whichever is nearest",
    "the order does not matter to me", "order does not matter to me", "the order does not matter",
    "order does not matter", "the order is not important", "order is not important", "that is all",
    "that is it", "i do not care",
    // a wish about the drone wrapped round the ask ("i need it to reach X"), a hedge said again
    "i would like it to", "i need it to", "i want it to", "i would like to see it",
    "i just want to see it", "i want to see it", "it does not really matter",
    "does not really matter", "honestly", "whichever you can reach", "whichever you can get to",
    "whichever one you can reach",
    // the drone spoken of as "it" in a request ("i would like it to hover at X")
    "i would like for it to", "make sure it", "make sure that it", "the job is to",
    "the idea is to",
    // the watcher's wish to see the drone do it ("i just want to see it get the key")
    "i want to see the drone", "i would like to see the drone", "i need to see it", "let us see it",
    "it has to", "it needs to", "it will have to", "it is supposed to", "it ought to"};

/// Asides that state nothing ("of course", "honestly", "really"), dropped before the filler is
/// (so that "i really need you to" is "i need you to"): what they qualify is read.
inline constexpr sv asides[] = {"of course", "honestly", "really", "today", "for now",
                                "actually",  "oh",       "um",     "uh",    "erm",
                                "hmm",       "ah",       "at all"};
/// Words that only make the next one stronger ("keep well clear of X", "stay safely below
/// 3 m"), dropped before one of `intensified`.
inline constexpr sv intensifiers[] = {"well", "safely", "comfortably", "low"};
inline constexpr sv intensified[] = {"clear", "away",   "below",   "above",  "under",
                                     "over",  "out",    "outside", "inside", "within",
                                     "off",   "beyond", "back",    "behind", "clear of"};
/// Requests that carry no meaning at the start of a sentence only ("can you go to X"): inside
/// one they are a permission ("only then can you enter X").
inline constexpr sv opening_filler[] = {"can you",          "could you",       "would you",
                                        "will you",         "could the drone", "can the drone",
                                        "would the drone",  "can you please",  "could you please",
                                        "would you please", "would you mind"};
/// Participles of position that "be" takes as its progressive ("be sitting on X"), dropped
/// before one of `position_particles`.
inline constexpr sv position_participles[] = {"sitting", "waiting",   "hovering",   "parked",
                                              "resting", "perched",   "positioned", "located",
                                              "landed",  "stationed", "idling",     "floating"};
inline constexpr sv position_particles[] = {"at", "on", "in", "inside", "over", "above", "back"};
/// Words that only say a number is not exact ("for about 4 s", "around 2 m"), dropped before
/// a number with its unit; and after a unit ("10 s or so", "2 m give or take").
inline constexpr sv approximations[] = {"about", "around", "roughly", "approximately", "approx",
                                        "some",  "circa",  "say",     "like"};
/// Hedges of speech ("like", "kind of"), dropped at a clause's start before a verb ("and like
/// hover there", "like do not fly above 2 m"); "things like shelves" keeps its word.
inline constexpr sv hedges[] = {"like", "kind of", "sort of", "you know"};
/// Words that take back what was just said and say it again ("obstacle four no wait obstacle
/// five", "pad d i mean pad e", "the chest the treasure chest i mean"): the place said after
/// them replaces the one before (grounding.hpp); one they cannot place is refused.
inline constexpr sv repair_markers[] = {
    "i mean",   "no wait", "no wait i mean", "wait no",   "sorry i mean", "i mean sorry",
    "no sorry", "sorry",   "or rather",      "no i mean", "oops",         "oops i mean"};
/// Words before "corner" after a name that say where it stands ("the goal up in the top
/// corner"): read when its box stands there.
inline constexpr sv corner_words[] = {"top", "bottom", "far"};
/// Letters as spoken and transcribed ("pad dee"), read as the letter after a noun whose objects
/// are named by letters.
inline constexpr std::pair<sv, sv> letter_names[] = {
    {"ay", "a"}, {"bee", "b"}, {"cee", "c"}, {"see", "c"}, {"sea", "c"},  {"dee", "d"},
    {"ee", "e"}, {"eff", "f"}, {"ef", "f"},  {"gee", "g"}, {"aitch", "h"}};
/// Number words as a voice transcript mishears them ("obstacle for", "shelf too", "all for
/// rooms"), read as the number only after a noun that names a numbered object, or before a
/// plural after "all" / "the".
inline constexpr std::pair<sv, int> number_homophones[] = {{"for", 4}, {"too", 2}, {"won", 1}};
inline constexpr sv approximation_tails[] = {"or so", "ish", "or thereabouts", "give or take",
                                             "more or less"};
/// The drone as the object of a verb that asks something of it ("keep the drone at least 1 m
/// from X", "never let it go above 4 m"): the verb reads as said of the drone itself.
inline constexpr sv drone_objects[] = {
    "it",         "the drone", "the robot",    "the uav",    "the quadcopter",
    "the copter", "yourself",  "the aircraft", "your drone", "the vehicle"};
/// Verbs that have the drone do what the verb after it says ("then have it fly to X", "get
/// the drone to wait at Y", "let it hover on pad a"): the drone and the verb before it are
/// dropped (normalise.hpp's drone_verbs(); only before a verb of the grammar).
inline constexpr sv causative_verbs[] = {"have", "let", "make", "get", "tell", "ask"};
/// Subjects before a verb: after one, a causative verb is a verb of its own ("once you have it").
inline constexpr sv subject_pronouns[] = {"i",          "you", "we",      "they",    "he",
                                          "she",        "it",  "drone",   "robot",   "copter",
                                          "quadcopter", "uav", "vehicle", "aircraft"};
/// Labels that head a list of tasks ("patrol: pad b, then pad d", "inspection round: ..."),
/// dropped with the colon after them at a sentence start (never without it: "patrol the
/// corridor" is a verb).
inline constexpr sv labels[] = {"patrol",       "task",     "tasks",        "mission",
                                "plan",         "route",    "inspection",   "inspection round",
                                "round",        "job",      "test",         "sequence",
                                "instructions", "the plan", "the route",    "the task",
                                "the mission",  "step one", "patrol a bit", "a quick patrol",
                                "a patrol"};
/// Words a person calls the drone by, dropped with the comma after them at a sentence start.
inline constexpr sv vocatives[] = {"robot",     "drone",     "copter",   "quadcopter",
                                   "uav",       "hey drone", "ok drone", "okay drone",
                                   "hey robot", "crazyflie"};

/// Words of position that end the names of the parts of one thing (slab_west, wall_low).
inline constexpr sv position_words[] = {
    "north", "south", "east",  "west", "middle", "mid",  "centre", "center", "central", "low",
    "high",  "upper", "lower", "top",  "bottom", "left", "right",  "front",  "back",    "inner",
    "outer", "ne",    "nw",    "se",   "sw",     "n",    "s",      "e",      "w"};

inline constexpr std::array<sv, 10> ordinals{"first", "second",  "third",  "fourth", "fifth",
                                             "sixth", "seventh", "eighth", "ninth",  "tenth"};

/// Motion verbs that make a goal of the places after them (with a particle or not).
inline constexpr sv motion_verbs[] = {
    "reach", "go", "fly", "visit", "get", "navigate", "move", "head", "travel", "be back in",
    "proceed", "land", "return", "come", "arrive", "make your way", "find your way", "pick up",
    "collect", "fetch", "grab", "enter", "end up", "hop", "drive", "continue", "go back",
    "fly back", "come back", "head back", "get back", "move back", "pass by", "stop", "touch",
    "tag", "drop off", "drop at", "drop it at", "drop it off at", "proceed on", "take", "use",
    "make a stop", "stop by", "swing by", "pop over", "be at", "be on", "get over to",
    "fly over to", "go over to", "be back at", "climb", "ascend", "descend", "make for", "head for",
    "aim for", "check", "check on", "check out", "carry", "bring", "zip", "zoom", "hurry", "rush",
    "dash", "cruise", "pop", "drop by", "pop by", "pop into", "nip", "deliver it", "deliver them",
    "drop it off", "drop it", "go see", "come see", "go look at", "look at", "take a look at",
    "have a look at", "go check", "go check out", "find", "locate", "seek out", "scoot", "go on to",
    "go on over to", "go up", "go down", "fly up", "fly down", "head up", "head down", "swing past",
    "swing over to", "swing through", "choose", "choose between", "select", "opt for", "pick",
    "pick between", "settle on", "settle into", "settle in", "settle down on", "settle down in",
    // "i need the drone at X": the state wanted, as "be at X"
    "i need the drone at", "i want the drone at", "i need the drone in", "i want the drone in",
    "i need the drone on", "i want the drone on", "i need you at", "i want you at", "i need you in",
    "i want you in", "i want it at", "i want it in", "i want it on", "i need it at", "i need it in",
    "i need it on", "i would like it at", "i would like it in", "i would like it on",
    "i would like the drone at", "i would like the drone in", "i would like the drone on", "hit",
    "go open", "look in on", "have a look in", "take a look in", "look in", "meet me at",
    "meet me in",
    // a verb with the drone as its object ("send it to X", "make it to X"), and landing
    "send it", "send the drone", "make it"};
/// The thing carried after a verb of carrying ("bring it to X", "take a box over to X").
inline constexpr sv cargo_words[] = {
    "it",           "them",    "something",  "the package", "a package", "the parcel",
    "a parcel",     "the box", "a box",      "the item",    "an item",   "the load",
    "the delivery", "stuff",   "the things", "the goods",   "the drone", "the robot"};
/// Verbs that take something at a place ("collect something from X"): with "from" and no
/// "to" they are a goal at X.
inline constexpr sv pickup_verbs[] = {"collect", "pick up", "grab", "fetch", "get", "take"};
/// Particles after a motion verb, before the place.
inline constexpr sv particles[] = {
    "to",        "towards",   "toward",         "into",        "in",          "inside",
    "at",        "over to",   "up to",          "onto",        "on",          "back to",
    "down to",   "over",      "all the way to", "straight to", "directly to", "right to",
    "on to",     "in to",     "out to",         "by",          "for",         "to reach",
    "through",   "via",       "past",           "off at",      "off in",      "the way to",
    "across to", "around to", "up at"};
/// Words before a place that say "somewhere in it" (a goal is reached anywhere inside).
inline constexpr sv locatives[] = {
    "anywhere on",     "somewhere on",    "any point on",     "a spot on",     "anywhere in",
    "anywhere inside", "anywhere within", "a spot in",        "a spot inside", "a point in",
    "a point inside",  "somewhere in",    "somewhere inside", "some point in", "any point in",
    "any spot in",     "any part of",     "some part of",     "the inside of", "the interior of",
    "the area of",     "the middle of",   "the center of",    "the centre of"};
/// Words that make the next place a stop on the way.
inline constexpr sv via_words[] = {"via",
                                   "through",
                                   "by way of",
                                   "passing through",
                                   "passing by",
                                   "passing",
                                   "past",
                                   "going through",
                                   "going via",
                                   "flying through",
                                   "by passing through",
                                   "stopping at",
                                   "stopping by",
                                   "after passing through",
                                   "after going through",
                                   "crossing",
                                   "thru",
                                   "using",
                                   "by using",
                                   "taking",
                                   "by taking",
                                   "by going through",
                                   "going by way of",
                                   "entering by",
                                   "entering through",
                                   "entering via",
                                   "going in by",
                                   "going in through",
                                   "coming in by",
                                   "coming in through",
                                   "getting in by",
                                   "getting in through"};
/// Phrases for "on the way to" (pass X on the way to Y).
inline constexpr sv on_the_way[] = {
    "on the way to",        "on your way to",      "on its way to",        "en route to",
    "along the way to",     "before going on to",  "before continuing to", "and continue to",
    "and then continue to", "and on to",           "on the way up to",     "on your way up to",
    "on the way down to",   "on your way down to", "on the way over to",   "on your way over to"};
/// Verbs that mean "pass through X" on their own (a stop on the way once an order is said).
inline constexpr sv pass_verbs[] = {
    "pass through",  "go through",     "fly through",    "pass",
    "go in through", "fly in through", "get in through", "come in through",
    "go in via",     "fly in via",     "cross",          "travel through",
    "move through",  "go via",         "fly via",        "pass by"};

/// Verbs of avoidance (no negation needed); terse writers drop the preposition ("keep clear
/// obstacle 5", "keep out obstacle 5", "clear of walls", "outside all walls").
inline constexpr sv avoid_verbs[] = {"avoid",
                                     "stay away from",
                                     "stay out of",
                                     "keep out of",
                                     "keep away from",
                                     "steer clear of",
                                     "stay clear of",
                                     "keep clear of",
                                     "keep off",
                                     "stay off",
                                     "keep your distance from",
                                     "dodge",
                                     "evade",
                                     "circumvent",
                                     "go around",
                                     "fly around",
                                     "bypass",
                                     "keep outside of",
                                     "keep outside",
                                     "stay outside of",
                                     "stay outside",
                                     "remain outside of",
                                     "remain outside",
                                     "remain out of",
                                     "be away from",
                                     "stay far from",
                                     "stay well away from",
                                     "keep well away from",
                                     "stay out from",
                                     "keep from entering",
                                     "refrain from entering",
                                     "avoid entering",
                                     "avoid going into",
                                     "avoid flying into",
                                     "avoid touching",
                                     "avoid hitting",
                                     "avoid crashing into",
                                     "avoid colliding with",
                                     "avoid bumping into",
                                     "avoid going through",
                                     "avoid flying through",
                                     "avoid passing through",
                                     "avoid crossing",
                                     "no hitting",
                                     "no touching",
                                     "no crashing into",
                                     "no bumping into",
                                     "no entering",
                                     "no going into",
                                     "no flying into",
                                     "no flying over",
                                     "no contact with",
                                     "ignore",
                                     "watch out for",
                                     "look out for",
                                     "be careful of",
                                     "be careful around",
                                     "beware of",
                                     "mind",
                                     "keep out of the way of",
                                     "stay out of the way of",
                                     "keep clear",
                                     "stay clear",
                                     "keep out",
                                     "stay out",
                                     "clear of",
                                     "outside"};
/// Words that negate a motion verb into avoidance ("never enter", "do not go into").
inline constexpr sv negations[] = {"never",
                                   "do not",
                                   "not",
                                   "does not",
                                   "never ever",
                                   "at no point",
                                   "at no time",
                                   "under no circumstances",
                                   "no",
                                   "can not",
                                   "will not",
                                   "do not ever",
                                   "never once",
                                   "you are not allowed to",
                                   "you are not allowed",
                                   "you may not",
                                   "not allowed to",
                                   "not allowed",
                                   "you are not permitted to",
                                   "not permitted to",
                                   "you can not",
                                   "you are not to",
                                   "try not to",
                                   "try to not",
                                   "be careful not to",
                                   "take care not to",
                                   "careful not to",
                                   "make sure not to",
                                   "make sure you do not",
                                   "see that you do not",
                                   "try never to"};
/// What follows a negation to make avoidance.
inline constexpr sv negated_verbs[] = {
    "enter", "touch", "hit", "go into", "go in", "go inside", "go through", "go to", "fly into",
    "fly in", "fly inside", "fly through", "fly to", "fly over", "pass through", "pass", "cross",
    "collide with", "bump into", "crash into", "run into", "visit", "get into", "get in",
    "move into", "move through", "travel through", "come into", "set foot in", "intrude into",
    "intrude on", "reach", "land in", "land on", "go", "fly", "hit any", "touch any", "be in",
    "be inside", "step into", "move in", "through", "into", "use", "go past", "fly past", "clip",
    "graze", "scrape", "brush", "knock into", "smash into", "brush against", "go up to",
    "go down to", "fly up to", "fly down to", "go onto", "go up into", "bump", "bump against",
    "knock", "knock into", "scratch",
    // the past after "it would be great if it never ...": the same ask
    "bumped into", "touched", "hit any", "entered", "crashed into", "went into", "collided with",
    "flew into", "ran into", "crash in to", "bump in to", "run in to", "smash in to", "knock in to",
    "fly in to", "go in to"};
/// After "without": avoidance gerunds.
inline constexpr sv without_verbs[] = {
    "entering",      "touching",       "hitting",        "going into",     "going in",
    "going through", "flying into",    "flying through", "flying in",      "passing through",
    "crossing",      "colliding with", "bumping into",   "crashing into",  "running into",
    "visiting",      "getting into",   "moving through", "flying over",    "hitting any",
    "touching any",  "coming into",    "crashing",       "crashing in to", "bumping in to",
    "running in to"};
/// "X is off limits", "X are forbidden": the place before these is avoided.
inline constexpr sv forbidden_words[] = {
    "off limits", "forbidden", "not allowed", "prohibited", "out of bounds", "a no go",
    "a no go zone", "no go", "banned", "dangerous", "to be avoided", "be avoided", "avoided",
    "not to be entered", "closed", "blocked", "restricted", "not permitted", "to avoid",
    // the passive negated ("the walls must not be touched": "must" is filler)
    "not be touched", "not be entered", "not be hit", "never be touched", "never be entered",
    "not to be touched", "be left alone", "not be crossed", "not to be hit", "is not to be touched",
    "are not to be touched", "are not to be entered", "may not be touched", "can not be touched",
    "may not be entered", "can not be entered", "may not be hit", "can not be hit",
    "may never be touched", "may not be crossed"};
/// "none of the walls may be touched", "no part of the east wall": every one of the places
/// after them (never a choice: "none" is no misspelling of "one").
inline constexpr sv none_words[] = {"none of", "no part of", "not one of", "no one of",
                                    "none of the parts of"};
/// What follows "none of" and its places (the modal, then the passive): every one avoided.
inline constexpr sv none_passive[] = {"may be touched",
                                      "can be touched",
                                      "should be touched",
                                      "shall be touched",
                                      "be touched",
                                      "are to be touched",
                                      "is to be touched",
                                      "may be hit",
                                      "can be hit",
                                      "be hit",
                                      "may be entered",
                                      "can be entered",
                                      "be entered",
                                      "may be crossed",
                                      "be crossed",
                                      "may be flown into",
                                      "may be bumped into",
                                      "get touched",
                                      "gets touched",
                                      "is touched",
                                      "are touched",
                                      "is hit",
                                      "are hit",
                                      "get hit",
                                      "is entered",
                                      "are entered"};
/// Words before a place to avoid that say every part of it ("do not touch any part of the
/// east wall", "avoid every part of it").
inline constexpr sv part_words[] = {
    "any part of", "part of",    "every part of",  "all parts of",   "any parts of",
    "parts of",    "any bit of", "any section of", "any portion of", "the whole of"};
/// After "stay there": to the end of the flight.
inline constexpr sv until_end[] = {"until the end",
                                   "till the end",
                                   "until the flight ends",
                                   "till the flight ends",
                                   "until the end of the flight",
                                   "to the end",
                                   "until the very end",
                                   "for the rest of the flight",
                                   "until the mission ends",
                                   "until the end of the mission",
                                   "forever",
                                   "from then on",
                                   "for good",
                                   "for the remaining time",
                                   "for the remainder of the flight",
                                   "for the rest of the time",
                                   "until the flight is over",
                                   "till the end of the flight",
                                   "till the flight is over",
                                   "until the mission is over",
                                   "till the mission is over",
                                   "until time runs out",
                                   "till time runs out",
                                   "until the time is up",
                                   "until we are done",
                                   "until you are done"};
/// After an avoidance: it holds until the goal of the clause is reached.
inline constexpr sv on_the_way_end[] = {
    "before that",  "before then",      "until then",  "till then",         "on the way",
    "on your way",  "along the way",    "en route",    "on the way there",  "while getting there",
    "on its way",   "on the way to it", "as you go",   "on your way there", "in between",
    "on the route", "to get there",     "to reach it", "to get to it",      "getting there"};
/// Verbs of containment (stay inside a place, or on a level).
inline constexpr sv stay_verbs[] = {"stay in",
                                    "stay inside",
                                    "stay within",
                                    "remain in",
                                    "remain inside",
                                    "remain within",
                                    "keep inside",
                                    "keep within",
                                    "keep in",
                                    "stay on",
                                    "remain on",
                                    "keep to",
                                    "stay at",
                                    "be in",
                                    "be inside",
                                    "be within",
                                    "always be in",
                                    "stay confined to",
                                    "be confined to",
                                    "remain confined to",
                                    "keep yourself in",
                                    "fly only in",
                                    "fly only inside",
                                    "fly within",
                                    "fly inside",
                                    "only fly in",
                                    "only fly inside",
                                    "stay inside of",
                                    "stay somewhere in",
                                    "operate in",
                                    "operate within",
                                    "are confined to",
                                    "stay",
                                    "you are confined to",
                                    "keep it in",
                                    "keep it inside",
                                    "keep it within"};
/// Verbs of leaving that, negated, mean containment ("never leave X").
inline constexpr sv leave_verbs[] = {
    "leave",         "exit",       "go outside", "go outside of", "fly outside", "fly outside of",
    "go out of",     "fly out of", "get out of", "depart",        "depart from", "move out of",
    "wander out of", "stray from", "go beyond",  "fly beyond"};
/// Verbs of waiting at a place for a while.
inline constexpr sv dwell_verbs[] = {"stay",          "wait",          "hover",
                                     "remain",        "linger",        "loiter",
                                     "hold",          "hold position", "stay put",
                                     "pause",         "rest",          "sit",
                                     "park",          "idle",          "hang",
                                     "hang around",   "stop",          "hold your position",
                                     "keep hovering", "dwell",         "be",
                                     "hang out",      "hang about",    "hover around",
                                     "wait around",   "sit tight",     "chill",
                                     "loiter around", "stick around",  "stay put",
                                     "keep",          "hold still",    "stay still",
                                     "keep still",    "remain still",  "sit still",
                                     "hover still",   "hold steady",   "float",
                                     "float around",  "hover in place"};
/// Holding a position, said longer ("hold its position there for 6 s"; "its" is spelled out
/// as "it is" before the grammar reads it): read as `dwell_verbs` are.
inline constexpr sv hold_verbs[] = {
    "hold it is position", "keep it is position", "hold it is place", "keep your position",
    "hold the position",   "stay stationary",     "remain stationary"};
/// Participles after a stay that only say it again ("stay at the statue for 16 s, just
/// hanging around"): read as nothing after a clause that said a stay.
inline constexpr sv dwell_restatements[] = {
    "hanging around",  "hanging out",      "hanging about",  "hovering",       "hovering there",
    "hovering around", "waiting",          "waiting there",  "waiting around", "sitting there",
    "sitting tight",   "holding position", "holding still",  "staying put",    "loitering",
    "idling",          "floating",         "floating there", "chilling",       "hovering in place"};
/// Words that refer back to the last place ("stay there", "hover in it").
inline constexpr sv there_words[] = {"there",
                                     "in it",
                                     "inside it",
                                     "in there",
                                     "at it",
                                     "at that spot",
                                     "at that place",
                                     "on it",
                                     "in that place",
                                     "at the spot",
                                     "for a while there",
                                     "in place",
                                     "in the air",
                                     "on that floor",
                                     "on that level",
                                     "on this floor",
                                     "in that room",
                                     "in this room",
                                     "in mid air",
                                     "in midair",
                                     "put"};

/// Connectives that order what follows after what came before.
inline constexpr sv then_words[] = {"then",
                                    "and then",
                                    "after that",
                                    "afterwards",
                                    "afterward",
                                    "next",
                                    "finally",
                                    "lastly",
                                    "and finally",
                                    "and lastly",
                                    "then finally",
                                    "later",
                                    "subsequently",
                                    "once there",
                                    "when done",
                                    "after which",
                                    "followed by",
                                    "and after that",
                                    "and afterwards",
                                    "and next",
                                    "at last",
                                    "eventually",
                                    "once done",
                                    "once that is done",
                                    "when that is done",
                                    "thereafter",
                                    "and thereafter",
                                    "from there",
                                    "and from there",
                                    "from there on",
                                    "and from there on",
                                    "then from there",
                                    "before finally",
                                    "and subsequently",
                                    "and later",
                                    "second",
                                    "third",
                                    "then after that",
                                    "after it",
                                    "and after it",
                                    "after this",
                                    "and after this",
                                    "only then",
                                    "and only then"};
/// Words that open the first of an ordered list ("first go to X, then ...").
inline constexpr sv first_words[] = {
    "first",    "firstly",       "first of all", "to begin",      "to begin with",
    "to start", "to start with", "start by",     "begin by",      "initially",
    "at first", "start with",    "begin with",   "start off with"};
/// Words after a clause that put it before the one that came earlier ("go to Y, but visit X
/// first").
inline constexpr sv first_after[] = {
    "first",   "beforehand",        "before that",        "before",
    "earlier", "before doing that", "before you do that", "prior to that"};
/// "before", "prior to", with a goal after them: the clause before comes first.
inline constexpr sv before_words[] = {"before",           "prior to",          "ahead of",
                                      "earlier than",     "before going to",   "before you go to",
                                      "before visiting",  "before reaching",   "before you reach",
                                      "before flying to", "before heading to", "before getting to",
                                      "before entering",  "before landing in", "before landing at",
                                      "before you visit", "before you get to", "before moving to",
                                      "before you enter"};
/// "after", with a goal after them: the goal after comes first.
inline constexpr sv after_words[] = {"after",
                                     "after reaching",
                                     "after you reach",
                                     "after visiting",
                                     "after you visit",
                                     "after you have reached",
                                     "after you have visited",
                                     "after getting to",
                                     "after you get to",
                                     "after going to",
                                     "after you go to",
                                     "once you reach",
                                     "once you have reached",
                                     "once you get to",
                                     "once you have visited",
                                     "once you visit",
                                     "when you reach",
                                     "when you have reached",
                                     "when you get to",
                                     "after you have been to",
                                     "once you have been to",
                                     "after being at",
                                     "after being in",
                                     "after you are at",
                                     "once at",
                                     "once in",
                                     "after arriving at",
                                     "after arriving in",
                                     "after you arrive at",
                                     "once you arrive at",
                                     "after collecting",
                                     "after you collect",
                                     "after picking up",
                                     "after you pick up",
                                     "once you have collected",
                                     "once you have picked up",
                                     "after getting",
                                     "after you get",
                                     "once you have",
                                     "once you get",
                                     "when you have",
                                     "after you have",
                                     "after landing in",
                                     "after landing at",
                                     "after you land in",
                                     "after you land at",
                                     "after the visit to",
                                     "following",
                                     "after you have gone to",
                                     "after you have flown to",
                                     "after flying to",
                                     "after you fly to",
                                     "having reached",
                                     "having visited",
                                     "having been to",
                                     "after hitting",
                                     "after touching",
                                     "after you touch",
                                     "after entering",
                                     "after you enter",
                                     "once inside",
                                     "after passing through",
                                     "after going through",
                                     "after you pass through",
                                     "once the drone is in",
                                     "once the drone is at",
                                     "once the drone is on",
                                     "once it is in",
                                     "once it is at",
                                     "once you are in",
                                     "once you are at",
                                     "once you are on",
                                     "when the drone is in",
                                     "when the drone is at",
                                     "when you are in",
                                     "when you are at",
                                     "once the drone reaches",
                                     "once the drone has reached",
                                     "once the drone gets to",
                                     "once the drone arrives at",
                                     "once the drone arrives in",
                                     "when the drone reaches",
                                     "when the drone gets to",
                                     "once the drone has arrived at",
                                     "once the drone has arrived in"};
/// Participles after "once you have", "after you have" before the place ("once you have got
/// the key").
inline constexpr sv participles[] = {
    "got",         "gotten",          "been in",      "been at",        "been to",
    "seen",        "visited",         "reached",      "collected",      "picked up",
    "grabbed",     "touched",         "entered",      "checked",        "fetched",
    "been inside", "been through",    "gone through", "passed through", "flown through",
    "passed",      "crossed",         "used",         "gone to",        "flown to",
    "arrived at",  "arrived in",      "made it to",   "landed on",      "landed at",
    "landed in",   "tagged",          "found",        "cleared",        "been by",
    "stopped at",  "stopped by",      "checked on",   "checked out",    "looked at",
    "taken",       "dropped off",     "delivered to", "held",           "secured",
    "obtained",    "grabbed hold of", "got hold of",  "gotten hold of", "made it into",
    "come to",     "got to",          "gotten to"};
/// Verbs of an event that ends a restriction, in their base form (event() reads them in any
/// tense: "reach", "reaching", "reaches", "reached" are the participles' table).
inline constexpr sv event_verbs[] = {
    "at",           "in",    "reach",      "visit",     "get",     "get to",  "collect",
    "pick up",      "touch", "enter",      "arrive at", "go to",   "fly to",  "go through",
    "pass through", "see",   "use",        "cross",     "hold",    "have",    "grab",
    "fetch",        "take",  "make it to", "land on",   "land at", "land in", "get hold of",
    "possess",      "carry", "secure",     "find",      "obtain",  "hit",     "come to",
    "get into",     "be at", "be in",      "be inside", "tag",     "clear",   "hold onto"};
/// "until you reach X": the event that ends a restriction.
inline constexpr sv until_words[] = {"until",
                                     "until you reach",
                                     "until you have reached",
                                     "until you get to",
                                     "until you have visited",
                                     "until you visit",
                                     "until you have been to",
                                     "until reaching",
                                     "until visiting",
                                     "until after",
                                     "until after you reach",
                                     "until after you have reached",
                                     "until you have",
                                     "until you get",
                                     "until you collect",
                                     "until you have collected",
                                     "until you pick up",
                                     "until you have picked up",
                                     "until you are at",
                                     "until you are in",
                                     "till",
                                     "till you reach",
                                     "until you arrive at",
                                     "until you enter",
                                     "until you have entered",
                                     "unless you have reached",
                                     "unless you have visited",
                                     "unless you have",
                                     "until getting",
                                     "until collecting",
                                     "until picking up",
                                     "until you touch",
                                     "until you hit",
                                     "until you have touched",
                                     "before reaching",
                                     "before you reach",
                                     "before you have reached",
                                     "before you get to",
                                     "before visiting",
                                     "before you visit",
                                     "before you have visited",
                                     "before you have",
                                     "before getting",
                                     "before you get",
                                     "before collecting",
                                     "before you collect",
                                     "before picking up",
                                     "before you pick up",
                                     "before you have been to",
                                     "before you are at",
                                     "before arriving at",
                                     "before you arrive at",
                                     "before entering",
                                     "before you enter",
                                     "before touching",
                                     "before you touch",
                                     "prior to reaching",
                                     "prior to visiting",
                                     "before having reached",
                                     "before having visited",
                                     "before"};
/// Permissions ("after that you may enter X"): they lift a restriction once a goal is
/// reached and are no goal themselves.
inline constexpr sv permission_words[] = {"you may",
                                          "you can",
                                          "you are allowed to",
                                          "you are free to",
                                          "feel free to",
                                          "it is ok to",
                                          "it is fine to",
                                          "you are permitted to",
                                          "you are able to",
                                          "may",
                                          "can",
                                          "is allowed to",
                                          "are allowed to",
                                          "the drone may",
                                          "the drone can",
                                          "the drone is allowed to",
                                          "it is allowed to",
                                          "it may",
                                          "it can",
                                          "you may then",
                                          "you can then",
                                          "you may now",
                                          "you can now",
                                          "are you allowed to",
                                          "are you allowed",
                                          "are you permitted to",
                                          "may you",
                                          "can you",
                                          "could you",
                                          "can the drone",
                                          "you are allowed",
                                          "you are permitted",
                                          "you are free",
                                          "you have permission to",
                                          "it is okay to",
                                          "it is alright to"};
/// Releases that name no place ("after that you can go anywhere", "then do what you like"):
/// the restrictions said before end at the event; nothing is asked of the drone.
inline constexpr sv release_words[] = {"you can go anywhere",
                                       "you may go anywhere",
                                       "you can go wherever",
                                       "you may go wherever",
                                       "you can go wherever you like",
                                       "you can go wherever you want",
                                       "go wherever you like",
                                       "go wherever you want",
                                       "go anywhere",
                                       "you can fly anywhere",
                                       "you can fly freely",
                                       "you can do what you like",
                                       "you can do whatever you like",
                                       "you can do whatever you want",
                                       "do what you like",
                                       "do what you want",
                                       "do whatever you like",
                                       "do whatever you want",
                                       "you are free",
                                       "it is fine",
                                       "it is ok",
                                       "no more restrictions",
                                       "no restrictions",
                                       "i do not really care what it does",
                                       "i do not care where it goes",
                                       "it can go anywhere",
                                       "it can do what it wants",
                                       "it can do whatever it wants",
                                       "it can do what it likes",
                                       "it can do whatever it likes",
                                       "do whatever",
                                       "you can fly wherever",
                                       "you may fly wherever",
                                       "you can fly wherever you like",
                                       "you can fly wherever you want",
                                       "fly wherever",
                                       "fly wherever you like",
                                       "fly wherever you want",
                                       "you can fly where you like",
                                       "you can go where you like",
                                       "you can go where you want",
                                       "you can fly around freely",
                                       "you can roam freely",
                                       "it can fly wherever",
                                       "it can go wherever"};
/// Releases of one direction ("then you may climb"): read only where every restriction said
/// before already ends at that event (they say it again).
inline constexpr sv release_again_words[] = {
    "you may climb",     "you can climb",     "you may go up",      "you can go up",
    "you may go higher", "you can go higher", "you may fly higher", "you can fly higher"};
/// "you can ignore X": nothing is asked of X (an avoidance of X said before is lifted).
inline constexpr sv ignore_words[] = {
    "you can ignore",     "you may ignore",           "ignore",          "feel free to ignore",
    "do not worry about", "you do not need to avoid", "no need to avoid"};
/// "the others you can ignore": the rest of a group restricted before, asked nothing.
inline constexpr sv rest_words[] = {"the others", "the other ones", "the rest", "everything else",
                                    "anything else"};
/// Statements that a door opens at an event ("the door opens when you reach the key").
inline constexpr sv opens_words[] = {
    "opens",        "will open",      "unlocks",          "will unlock",
    "opens up",     "becomes open",   "is opened",        "is unlocked",
    "will be open", "will be opened", "will be unlocked", "gets unlocked",
    "gets opened",  "is open",        "is only open",     "can be opened",
    "open",         "unlock"};
inline constexpr sv locked_words[] = {
    "is locked",        "is closed",      "stays locked",   "stays closed",   "remains locked",
    "remains closed",   "will be locked", "will be closed", "is shut",        "are locked",
    "are closed",       "stays shut",     "remains shut",   "will stay shut", "stays closed",
    "will stay closed", "is kept shut",   "is kept closed", "is kept locked"};

/// Words of choice between goals.
inline constexpr sv or_words[] = {"or",       "or else",    "or alternatively", "alternatively",
                                  "or maybe", "or perhaps", "whichever of"};
/// Remarks after a choice that leave it to the drone ("pad c or pad d, either one is fine",
/// "the statue or the reception, whichever you like"): read only after places joined by "or".
inline constexpr sv choice_tails[] = {"whichever",
                                      "whichever you like",
                                      "whichever you prefer",
                                      "whichever you want",
                                      "whichever is easier",
                                      "whichever is closer",
                                      "whichever is nearer",
                                      "whichever is best",
                                      "either one is fine",
                                      "either is fine",
                                      "either one will do",
                                      "either will do",
                                      "either one",
                                      "either works",
                                      "either one works",
                                      "any of them is fine",
                                      "it does not matter which",
                                      "does not matter which",
                                      "your choice",
                                      "your pick",
                                      "you choose",
                                      "you pick"};
/// Quantifiers: a choice ("any of the rooms") or all ("all the rooms").
inline constexpr sv choice_quantifiers[] = {"any of the", "any one of the",
                                            "one of the", "either of the",
                                            "either the", "either",
                                            "any of",     "one of",
                                            "a",          "an",
                                            "whichever"};
inline constexpr sv all_quantifiers[] = {
    "all the", "all of the", "all",          "every",          "each",   "each of the", "both the",
    "both",    "any",        "every single", "each and every", "all of", "any other"};
/// Words that say what every one of a group is ("all the landing pads", "every coloured
/// room"), read so only before a plural the scene names and only where its names do not use them.
inline constexpr sv group_modifiers[] = {"landing",  "coloured",  "colored", "colourful",
                                         "numbered", "lettered",  "marked",  "different",
                                         "various",  "individual"};
/// Words for "in the order said" and "in any order".
inline constexpr sv in_order[] = {"in this order",       "in that order",      "in order",
                                  "one after the other", "one after another",  "in sequence",
                                  "sequentially",        "in the order given", "in the given order",
                                  "in the order listed", "respectively",       "in turn"};
inline constexpr sv any_order[] = {"in any order",
                                   "either order",
                                   "order free",
                                   "no order",
                                   "no particular order",
                                   "any sequence",
                                   "in either order",
                                   "in whatever order",
                                   "in no particular order",
                                   "in any sequence",
                                   "order does not matter",
                                   "the order does not matter",
                                   "whatever order",
                                   "in whichever order",
                                   "in whichever order is easier",
                                   "in whichever order is easiest",
                                   "in whichever order is best",
                                   "in whichever order you like",
                                   "in whichever order you prefer",
                                   "in whatever order is easiest",
                                   "in whatever order is easier",
                                   "any order",
                                   "any order you like",
                                   "in any order you like",
                                   "any order you want",
                                   "in any order you want",
                                   "in whatever order you like",
                                   "whatever order you like",
                                   "in any order you prefer",
                                   "order is up to you",
                                   "the order is up to you",
                                   "order does not matter",
                                   "no particular order",
                                   "the order is yours"};

/// The end of the flight ("finish at X", "be back at X at the end").
inline constexpr sv finish_verbs[] = {"finish at",
                                      "finish in",
                                      "end at",
                                      "end in",
                                      "end up at",
                                      "finish inside",
                                      "finish the flight inside",
                                      "end inside",
                                      "finish back in",
                                      "finish back at",
                                      "end back in",
                                      "end back at",
                                      "be back in",
                                      "be back at",
                                      "finish on",
                                      "end on",
                                      "end up in",
                                      "end up on",
                                      "end the flight at",
                                      "end the flight in",
                                      "finish the flight at",
                                      "finish the flight in",
                                      "end your flight at",
                                      "end your flight in",
                                      "conclude at",
                                      "terminate at",
                                      "complete the flight at",
                                      "end the mission at",
                                      "finish the mission at",
                                      "finish by landing at",
                                      "finish by landing in",
                                      "finish by landing on",
                                      "end by landing at",
                                      "end by landing in",
                                      "end by landing on",
                                      "end the flight inside",
                                      "finish the flight on",
                                      "end the flight on",
                                      "finish up at",
                                      "finish up in",
                                      "wrap up at",
                                      "wrap up in",
                                      "park at",
                                      "park on",
                                      "park in",
                                      "be back"};
/// The end said with the flight as its subject ("the flight should end on pad d", "the mission
/// ends in the red room"; "should" is filler): after one of `flight_words`.
inline constexpr sv flight_end_verbs[] = {
    "end at",       "end in",        "end on",      "end inside",   "ends at",     "ends in",
    "ends on",      "ends inside",   "finish at",   "finish in",    "finish on",   "finishes at",
    "finishes in",  "finishes on",   "end up at",   "end up in",    "end up on",   "ends up at",
    "ends up in",   "ends up on",    "conclude at", "concludes at", "conclude in", "concludes in",
    "terminate at", "terminates at", "wrap up at",  "wraps up at",  "wrap up in",  "wraps up in"};
/// Verbs of ending, with what is ended after them ("wrap up the mission in X"): the end.
inline constexpr sv finish_heads[] = {"finish",    "end",      "wrap up",   "finish up",
                                      "end up",    "conclude", "terminate", "complete",
                                      "close out", "wind up",  "round off"};
inline constexpr sv flight_words[] = {
    "the flight",      "the mission", "your flight", "your mission", "the run", "your run",
    "the job",         "the trip",    "the tour",    "things",       "it all",  "everything",
    "the whole thing", "it"};
/// A remark about a thing opens so ("its in the corner"); see clauses.hpp's remark().
inline constexpr sv remark_openings[] = {
    "its", "it is", "they are", "this is", "that is", "which is", "which are", "these are",
    "those are", "it was", "it sits", "they sit", "it is only", "its only",
    // context and reasons, said of someone else ("that is when the camera records", "we are
    // testing the altimeter", "because the paint is wet"): the opening words are not asks
    "that is when", "that is why", "that is how", "that is because", "which is when",
    "which is why", "there is", "there are", "i am", "we are", "because", "since", "cause", "coz"};
/// Words that make a would-be remark ask something of the drone (then it is read, not
/// skipped), besides the grammar's verbs, negations and permissions.
inline constexpr sv remark_asks[] = {
    "you", "your", "drone", "target", "goal", "destination", "must", "should", "need", "needs",
    "have", "has", "first", "last", "after", "before", "until", "till", "end", "finish", "start",
    "time", "then", "once", "when", "while", "if", "unless", "except", "only if", "be", "want",
    "without", "wanted", "required",
    // negations, permissions, prohibitions, doors
    "never", "not", "no", "nothing", "nowhere", "may", "can", "allowed", "permitted", "free", "ok",
    "okay", "fine", "off", "limits", "forbidden", "prohibited", "bounds", "banned", "dangerous",
    "avoided", "closed", "blocked", "restricted", "locked", "shut", "open", "opens", "unlocked",
    "unlocks"};
/// Openings of a context clause said of someone or something other than the drone
/// (clauses.hpp's context_clause(): "the paint is still wet", "we are testing the sensor").
inline constexpr sv context_subjects[] = {
    "the",         "a",           "an",       "our",         "my",      "his",
    "her",         "their",       "these",    "those",       "we",      "we are",
    "we have",     "we have got", "they",     "they are",    "he",      "he is",
    "she",         "she is",      "somebody", "somebody is", "someone", "someone is",
    "people",      "people are",  "everyone", "everybody",   "it has",  "it has got",
    "that one is", "this one is", "i am",     "i have",      "i"};
/// The openings of context_subjects that are determiners: a verb must follow their noun.
inline constexpr sv context_determiners[] = {"the", "a",   "an",    "our",   "my",
                                             "his", "her", "their", "these", "those"};
/// Words before "to" / "of" that make a preposition of place ("next to", "in front of").
inline constexpr sv context_locative_heads[] = {"next", "close", "front", "top",
                                                "side", "sides", "left",  "right"};
/// Openings of a purpose after "so" ("so it can top up the battery", "so it registers").
inline constexpr sv context_purpose[] = {"it",  "they", "we", "he",  "she", "someone", "somebody",
                                         "the", "a",    "an", "our", "my",  "their"};
/// The one modal a purpose may hold ("so the magnet can latch onto it").
inline constexpr sv context_modals[] = {"can", "could", "will", "would", "might"};
/// Verbs after a place that make it the subject of a context clause ("rack 1 is in the way").
inline constexpr sv context_copulas[] = {"is",    "are",  "was",    "were",  "has",   "have",
                                         "sits",  "sit",  "hangs",  "hang",  "looks", "look",
                                         "seems", "seem", "stands", "stand", "stick", "sticks"};
/// Words besides remark_asks that keep a clause from being context: they could make a goal
/// optional, an avoidance or a choice ("pad b is optional", "the key does not count").
inline constexpr sv context_asks[] = {
    "optional", "mandatory", "necessary", "needed",  "important", "priority", "skip",
    "ignore",   "ignored",   "instead",   "either",  "neither",   "nor",      "or",
    "matter",   "matters",   "count",     "counts",  "safe",      "unsafe",   "danger",
    "hazard",   "want",      "wants",     "needs",   "asked",     "asks",     "requires",
    "expects",  "prefer",    "prefers",   "careful", "try",       "please",   "avoid"};
/// Prepositions of place: a place after one in a context clause only says where its subject
/// is ("the forklift is parked by the gate").
inline constexpr sv context_locatives[] = {"by",   "near",   "beside", "in",     "on",
                                           "at",   "behind", "round",  "around", "next",
                                           "over", "under",  "above",  "below",  "inside"};
/// Words of a side or corner said of a place ("the goal in the top left corner").
inline constexpr sv side_words[] = {
    "top",       "bottom",     "far",        "left",       "right",      "upper",     "lower",
    "north",     "south",      "east",       "west",       "northeast",  "northwest", "southeast",
    "southwest", "north east", "north west", "south east", "south west", "back",      "front",
    "opposite",  "other",      "ne",         "nw",         "se",         "sw"};
/// Words of remarks that are no misspelling of a grammar word ("close" is not "closed").
inline constexpr sv remark_words[] = {"close", "marker", "corner", "today", "fragile", "shiny"};
/// Taking off, which every flight does first ("take off, go to X").
inline constexpr sv take_off_words[] = {"take off", "takeoff",      "lift off", "liftoff",
                                        "launch",   "get airborne", "power up", "start up"};
/// A place named as the goal by a copula: "the chest is your target", "your target is the
/// chest" (before and after the place).
inline constexpr sv copula_goal_after[] = {"is your target",
                                           "is the target",
                                           "is your goal",
                                           "is the goal",
                                           "is your destination",
                                           "is the destination",
                                           "is your objective",
                                           "is where you go",
                                           "is where you are going",
                                           "is where you need to go",
                                           "is where you should go",
                                           "is where i want you",
                                           "is the place to go",
                                           "is your stop",
                                           "is the aim",
                                           "is what we are after",
                                           "is what i am after",
                                           "is what we want",
                                           "is what i want",
                                           "is where it needs to go",
                                           "is where it should go",
                                           "is where it has to go",
                                           "is where it must go",
                                           "is where it goes"};
inline constexpr sv copula_goal_before[] = {
    "your target is", "the target is", "your destination is", "the destination is",
    "your objective is", "the objective is", "where you go is", "where you need to go is",
    "your goal is", "the place to go is", "your stop is",
    // bare role words before "is" ("Destination is the goal", "Target is the keycard")
    "destination is", "target is", "objective is",
    // a need said of a place ("we need pad f", "i need pad f checked by 70 s")
    "we need", "i need"};
/// "on the way there, do not touch rack 2": on the way to the place said last.
inline constexpr sv on_the_way_there[] = {"on the way there",       "on your way there",
                                          "on its way there",       "en route there",
                                          "along the way there",    "on the way over there",
                                          "on your way over there", "on the way there though"};
/// "be there within 40 s": the place said last, with a time (clauses.hpp's there_time_clause()).
inline constexpr sv be_there_words[] = {"be there", "get there", "arrive there", "be at it",
                                        "be in it", "reach it",  "make it there"};
/// "do it in 18 s max": the one goal of the task, with a time.
inline constexpr sv job_words[] = {"do it",         "do that", "do this",  "get it done",
                                   "get that done", "be done", "finish it"};
/// Modals before "be there" ("it should be there by 15 s", "ideally it would be there").
inline constexpr sv there_time_modals[] = {"should",  "must",         "would",   "will",
                                           "has to",  "needs to",     "need to", "have to",
                                           "ideally", "ideally would"};
/// "do everything on the ground floor: A, B, C": a place every goal after it lies in.
inline constexpr sv everything_in[] = {"do everything",  "do it all",       "do all of it",
                                       "do all of this", "do all that",     "do all this",
                                       "do this all",    "keep everything", "do the whole thing"};
/// Before "be there" at the end ("and still be up there when the flight ends").
inline constexpr sv still_words[] = {"still", "also", "up", "down", "back", "over"};
inline constexpr sv at_the_end[] = {"at the end",
                                    "at the end of the flight",
                                    "at the end of the mission",
                                    "when the flight ends",
                                    "when the mission ends",
                                    "when the flight is done",
                                    "when the mission is over",
                                    "when the flight finishes",
                                    "when you finish",
                                    "when it ends",
                                    "once the flight ends",
                                    "when you are done",
                                    "when done",
                                    "in the end",
                                    "at the very end",
                                    "to finish",
                                    "to end",
                                    "to finish off",
                                    "for the end",
                                    "at the finish",
                                    "when finished",
                                    "at the end of it",
                                    "when time runs out",
                                    "when the time runs out",
                                    "when time is up",
                                    "when the time is up",
                                    "when the flight is over",
                                    "once the flight is over",
                                    "at the close of the flight",
                                    "as the final stop",
                                    "as your final stop",
                                    "as the last stop",
                                    "for the finish"};
/// "by the end (of the flight)": some time before the flight ends, the whole flight as a
/// window ("be back at X by the end" is still the end of the flight: the verb says so).
inline constexpr sv by_the_end[] = {"by the end",
                                    "by the end of the flight",
                                    "by the end of the mission",
                                    "before the end",
                                    "before the end of the flight",
                                    "before the flight ends",
                                    "before time runs out",
                                    "before the time runs out",
                                    "any time",
                                    "anytime",
                                    "at any time during the flight",
                                    "by the time the flight ends",
                                    "by the time the flight is over",
                                    "by the time the mission ends",
                                    "by the time you finish",
                                    "by the time you are done"};
/// A place the goal reads in the passive ("the goal must be reached after 16 s").
inline constexpr sv passive_goal[] = {
    "be reached",   "is reached",   "be visited",   "is visited",       "get reached",
    "gets reached", "be entered",   "be touched",   "be collected",     "be picked up",
    "be checked",   "be inspected", "gets visited", "is to be reached", "is to be visited",
    "visited",      "reached"};
/// A moment said of a clock ("when the clock says 21 seconds", "once the timer reads 30 s"):
/// that moment, as "at T" (clauses.hpp's time_words()).
inline constexpr sv clock_words[] = {
    "when the clock says",    "when the clock reads",   "when the clock shows",
    "when the clock hits",    "when the clock is at",   "when the timer says",
    "when the timer reads",   "when the timer shows",   "when the timer hits",
    "when the timer is at",   "once the clock says",    "once the clock reads",
    "once the timer reads",   "once the timer says",    "as the clock hits",
    "when the clock strikes", "when the clock gets to", "when the timer gets to"};
/// After a deadline's time, the event it is counted from, which is the start of the flight
/// ("within one minute of take-off", "in 20 s from launch").
inline constexpr sv from_take_off[] = {
    "of take off",   "of takeoff",     "of taking off",   "of launch",
    "of launching",  "of the launch",  "of the start",    "of starting",
    "of lift off",   "of liftoff",     "from launch",     "after launch",
    "from lift off", "after lift off", "from the launch", "after the launch"};
/// "sometime after 16 s", "at some point in the last 5 s": once in the window, not all of it.
inline constexpr sv sometime_words[] = {"sometime",       "some time",       "at some point",
                                        "at some time",   "at some stage",   "at one point",
                                        "at some moment", "at any one point"};

/// Windows: deadlines, starts, ranges, and the whole flight.
inline constexpr sv deadline_words[] = {"not after",
                                        "and not after",
                                        "but not after",
                                        "within",
                                        "in the first",
                                        "by",
                                        "before",
                                        "no later than",
                                        "no later then",
                                        "in",
                                        "in under",
                                        "in less than",
                                        "at most",
                                        "in no more than",
                                        "no more than",
                                        "not later than",
                                        "at the latest by",
                                        "in at most",
                                        "inside of",
                                        "during the first",
                                        "for the first",
                                        "under",
                                        "less than",
                                        "in the next",
                                        "within the first",
                                        "by the time",
                                        "before the",
                                        "in the first",
                                        "up to",
                                        "the first"};
/// The deadline words that place an event ("reach X within 20 s"), not a span a restriction
/// could hold for ("avoid X for the first 20 s", "... before 20 s"): said of an avoidance, a
/// containment or a limit, they are a goal's deadline or a question.
inline constexpr sv event_deadline_words[] = {"within",
                                              "by",
                                              "in",
                                              "in under",
                                              "in less than",
                                              "no later than",
                                              "no later then",
                                              "not later than",
                                              "at the latest by",
                                              "in at most",
                                              "in no more than",
                                              "inside of",
                                              "not after",
                                              "and not after",
                                              "but not after"};
inline constexpr sv start_words[] = {
    "after",          "no earlier than", "not before",   "not earlier than",
    "at least",       "later than",      "once",         "from",
    "starting at",    "starting from",   "beginning at", "after the first",
    "after waiting",  "after at least",  "only after",   "no sooner than",
    "not sooner than"};
inline constexpr sv last_words[] = {"in the last",  "during the last", "within the last",
                                    "for the last", "in the final",    "during the final"};
inline constexpr sv always_words[] = {"at all times",
                                      "always",
                                      "the whole time",
                                      "all the time",
                                      "throughout",
                                      "throughout the flight",
                                      "the entire time",
                                      "for the whole flight",
                                      "during the whole flight",
                                      "during the entire flight",
                                      "for the entire flight",
                                      "the whole flight",
                                      "the entire flight",
                                      "at any time",
                                      "ever",
                                      "all along",
                                      "constantly",
                                      "continuously",
                                      "for the entire mission",
                                      "during the flight",
                                      "the whole way",
                                      "all the way",
                                      "throughout the mission",
                                      "during the mission",
                                      "for the duration",
                                      "for the whole time",
                                      "from start to finish",
                                      "from beginning to end",
                                      "the entire way",
                                      "in the meantime",
                                      "meanwhile",
                                      "while you are at it",
                                      "while you do it",
                                      "while you are doing it",
                                      "while doing it",
                                      "as you do it",
                                      "for the rest of the flight",
                                      "at every moment",
                                      "at any point",
                                      "at any moment"};

/// Altitude and coordinate limits.
inline constexpr sv upper_words[] = {"below", "under", "beneath", "lower than", "underneath",
                                     "no higher than", "not higher than", "at most", "no more than",
                                     "not more than", "less than", "not above", "not over", "up to",
                                     "a maximum of", "max", "maximum",
                                     // "do not go higher 2 m": "than" dropped
                                     "lower"};
inline constexpr sv lower_words[] = {"above",     "over",          "higher than",    "more than",
                                     "at least",  "no lower than", "not lower than", "not below",
                                     "not under", "no less than",  "a minimum of",   "min",
                                     "minimum",   "greater than",  "higher"};
inline constexpr sv altitude_words[] = {"altitude",
                                        "height",
                                        "z",
                                        "the altitude",
                                        "the height",
                                        "your altitude",
                                        "your height",
                                        "the z coordinate",
                                        "flight altitude",
                                        "the flight altitude",
                                        "flying altitude",
                                        "the flying altitude",
                                        "elevation",
                                        "the elevation",
                                        "flight level",
                                        "the flight level"};

/// Verbs that give a place room ("give the pillars a 1 m berth", "give every obstacle half a
/// metre of space"): with a distance and one of `berth_words`, a distance kept from it
/// (clauses.hpp's give_berth_clause()).
inline constexpr sv give_verbs[] = {"give", "always give", "give each of", "give all of"};
/// The room a distance is said as ("a 1 m berth", "half a metre of space", "a 1 meter gap").
inline constexpr sv berth_words[] = {
    "berth",         "wide berth", "of berth",     "of space",       "space",
    "of room",       "room",       "of clearance", "clearance",      "gap",
    "of gap",        "buffer",     "of buffer",    "of margin",      "margin",
    "of distance",   "distance",   "of air",       "of clear space", "clear space",
    "of separation", "separation", "safety gap",   "safety margin",  "safety buffer",
    "of free space", "free space", "of headroom",  "cushion",        "of cushion"};
/// Said before the distance of a berth ("give X a berth of 1 m", "keep a gap of 1 m to X").
inline constexpr sv berth_of_words[] = {
    "a berth of",  "a wide berth of", "a gap of", "a clearance of", "a margin of",
    "a buffer of", "a distance of",   "space of", "room of",        "a safety margin of"};
/// "only use the ground floor", "stick to the hall": containment in the one place the drone
/// starts in (clauses.hpp's stay_clause(); elsewhere "use" is a way: "use the door").
inline constexpr sv only_use_words[] = {"only use",     "use only",    "stick to",
                                        "keep to only", "only fly on", "stick to only",
                                        "only stay on", "only stay in"};

/// "near X", "close to X": no box of its own; read only with a distance.
inline constexpr sv near_words[] = {
    "near",   "close to",       "next to",   "nearby",        "beside",       "in the vicinity of",
    "around", "by the side of", "alongside", "anywhere near", "too close to", "close by"};

/// Sentences that state the task with a goal from one place to another ("deliver from X to Y").
inline constexpr sv from_verbs[] = {"deliver",
                                    "collect",
                                    "pick up",
                                    "grab",
                                    "fetch",
                                    "deliver the package",
                                    "deliver a package",
                                    "deliver the parcel",
                                    "carry",
                                    "carry the package",
                                    "bring",
                                    "bring the package",
                                    "take",
                                    "take the package",
                                    "transport",
                                    "transport the package",
                                    "move the package",
                                    "move the box",
                                    "fly",
                                    "go",
                                    "travel",
                                    "move",
                                    "head",
                                    "navigate",
                                    "get",
                                    "make your way",
                                    "shuttle",
                                    "ferry",
                                    "take the parcel",
                                    "bring the parcel",
                                    "carry the parcel",
                                    "deliver the box",
                                    "carry the box",
                                    "bring the box",
                                    "take the box",
                                    "deliver something",
                                    "bring something",
                                    "take something",
                                    "ferry the package",
                                    "fly a package",
                                    "fly the package",
                                    "deliver it",
                                    "bring it",
                                    "take it",
                                    "carry it"};

/// One family of phrasings, with a few of its words as they are listed to a person.
struct family {
  sv name;
  sv pattern;  ///< where the words go, X a place, T a time
  const sv* words;
  std::size_t count;
  std::size_t shown;  ///< how many of its words are listed
};

template <std::size_t N>
constexpr family make_family(sv name, sv pattern, const sv (&w)[N], std::size_t shown) {
  return {name, pattern, w, N, shown < N ? shown : N};
}

/// The families, in the order they are listed.
inline const std::array<family, 14>& families() {
  static const std::array<family, 14> f{
      make_family("goals", "VERB [to] X", motion_verbs, 12),
      make_family("stops on the way", "go to Y WORD X", via_words, 6),
      make_family("on the way", "pass X WORD Y", on_the_way, 3),
      make_family("order", "X, WORD Y", then_words, 6),
      make_family("order from the end", "go to Y, but visit X WORD", first_after, 3),
      make_family("choices", "go to X WORD Y", or_words, 2),
      make_family("avoidance", "WORD X", avoid_verbs, 8),
      make_family("negated motion", "never/do not WORD X", negated_verbs, 8),
      make_family("containment", "WORD X", stay_verbs, 6),
      make_family("until an event", "avoid X WORD Y", until_words, 5),
      make_family("permissions", "after that WORD enter X", permission_words, 4),
      make_family("end of the flight", "WORD X", finish_verbs, 5),
      make_family("deadlines", "WORD T", deadline_words, 6),
      make_family("altitude", "stay WORD 2 m", upper_words, 4)};
  return f;
}

/// The list of phrasings, for a refusal and `--help` (`width` > 0 wraps lines at it).
inline std::string phrasings(std::size_t width = 0) {
  std::string out = "Phrasings I understand:";
  std::size_t col = out.size();
  auto put = [&](const std::string& piece) {
    if (width > 0 && col + 1 + piece.size() > width) {
      out += "\n ";
      col = 1;
    } else {
      out += ' ';
      ++col;
    }
    out += piece;
    col += piece.size();
  };
  for (const family& f : families()) {
    std::string words;
    for (std::size_t i = 0; i < f.shown; ++i) words += (i ? " / " : "") + std::string(f.words[i]);
    std::string piece = std::string(f.name) + " (" + std::string(f.pattern) + ": " + words + ");";
    // Wrap inside a family at word boundaries.
    std::size_t b = 0;
    while (b < piece.size()) {
      std::size_t e = piece.find(' ', b);
      if (e == std::string::npos) e = piece.size();
      put(piece.substr(b, e - b));
      b = e + 1;
    }
  }
  put("times (\"within 20 s\", \"after 10 s\", \"between 10 and 20 s\", \"for 5 s\"),");
  put("lengths in m, cm or mm; names, parts of names, role words, plurals.");
  return out;
}

}  // namespace vernacopter::translate::lexicon
