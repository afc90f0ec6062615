//! Expected verdicts of the example cases, printed by
//! `python3 tests/oracle/evidence_cases.py` (rerun it with `--check
//! tests/it/evidence/` to compare).

use super::Expected;

// cases/evidence-glazing.yaml
#[rustfmt::skip]
pub(super) const GLAZING_EXPECTED: &[Expected] = &[
    ("1R", "LLL", 0.9430271798628924, &[]),
    ("1R", "LLL", 1.1419951695288504, &["LaunchDirection"]),
    ("1R", "LLL", 1.7397495183450906, &[]),
    ("1R", "LLL", 1.9336989325149858, &["LaunchDirection"]),
    ("1R", "LLH", 0.9841407905192617, &[]),
    ("1R", "LLH", 1.068449656110503, &[]),
    ("1R", "LLH", 1.7788269761636375, &[]),
    ("1R", "LLH", 1.8575484816816197, &[]),
    ("1R", "LHL", 0.17506621657622778, &["QuarterTurn", "Glazing"]),
    ("1R", "LHL", 0.2577731952547796, &["QuarterTurn", "Glazing", "LaunchDirection"]),
    ("1R", "LHL", 0.9278433835188125, &[]),
    ("1R", "LHL", 1.1568887693682057, &["LaunchDirection"]),
    ("1R", "LHL", 1.7222648440069819, &[]),
    ("1R", "LHL", 1.9525283637362407, &["LaunchDirection"]),
    ("1R", "LHL", 2.6919958102255124, &[]),
    ("1R", "LHL", 2.843426188435592, &[]),
    ("1R", "LHH", 0.9500764746226417, &[]),
    ("1R", "LHH", 1.1019945880915734, &["LaunchDirection"]),
    ("1R", "LHH", 1.7405773921954115, &[]),
    ("1R", "LHH", 1.8971412668797045, &["LaunchDirection"]),
    ("1R", "HLL", 0.018706785265642054, &["QuarterTurn", "Glazing"]),
    ("1R", "HLL", 0.29023149199528886, &["Glazing", "LaunchDirection"]),
    ("1R", "HLL", 0.680738368681149, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HLL", 0.9292973961391969, &["LaunchDirection"]),
    ("1R", "HLL", 1.2989025642552914, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HLL", 1.54593873605323, &["LaunchDirection"]),
    ("1R", "HLL", 2.022431348773573, &[]),
    ("1R", "HLL", 2.2662743882522234, &["LaunchDirection"]),
    ("1R", "HLH", 0.07500535906880068, &["QuarterTurn", "Glazing"]),
    ("1R", "HLH", 0.22298454895367936, &["QuarterTurn", "Glazing", "LaunchDirection"]),
    ("1R", "HLH", 0.6904189324251355, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HLH", 0.8944586633808387, &["LaunchDirection"]),
    ("1R", "HLH", 1.3057212253950041, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HLH", 1.5101022901834786, &["LaunchDirection"]),
    ("1R", "HLH", 2.03660132761707, &[]),
    ("1R", "HLH", 2.2128458486672136, &["LaunchDirection"]),
    ("1R", "HHL", 0.014121379203604751, &["QuarterTurn", "Glazing"]),
    ("1R", "HHL", 0.29530057244829866, &["Glazing", "LaunchDirection"]),
    ("1R", "HHL", 0.676998768742901, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HHL", 0.9331523668936293, &["LaunchDirection", "Constraint:max_height"]),
    ("1R", "HHL", 1.2940684280680543, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HHL", 1.5517304649461463, &["LaunchDirection"]),
    ("1R", "HHL", 2.010827369593911, &[]),
    ("1R", "HHL", 2.282270849178332, &["LaunchDirection"]),
    ("1R", "HHH", 0.056109283712978755, &["QuarterTurn", "Glazing"]),
    ("1R", "HHH", 0.23877457146031267, &["QuarterTurn", "Glazing", "LaunchDirection"]),
    ("1R", "HHH", 0.6831872068438886, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HHH", 0.9015454862090668, &["LaunchDirection"]),
    ("1R", "HHH", 1.297537560712349, &["ForwardRelease", "Constraint:max_height"]),
    ("1R", "HHH", 1.5192196934786473, &["LaunchDirection"]),
    ("1R", "HHH", 2.0176838372332497, &[]),
    ("1R", "HHH", 2.236203678401348, &["LaunchDirection"]),
    ("3R", "LLL", 0.00031726470240318953, &["QuarterTurn", "Glazing", "RunOver"]),
    ("3R", "LLL", 0.4413033152760197, &["Glazing", "RunOver"]),
    ("3R", "LLL", 0.8222021077960189, &["ForwardRelease", "RunOver"]),
    ("3R", "LLL", 1.2937298949321363, &["ForwardRelease", "RunOver"]),
    ("3R", "LLL", 1.568770600473199, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "LLH", 0.024715574858571274, &["QuarterTurn", "Glazing", "RunOver"]),
    ("3R", "LLH", 0.3808134219389952, &["Glazing", "RunOver"]),
    ("3R", "LLH", 0.8277591426686556, &["ForwardRelease", "RunOver"]),
    ("3R", "LLH", 1.257899278794968, &["RunOver"]),
    ("3R", "LLH", 1.568770600473199, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "LHL", 0.00024429324386821786, &["QuarterTurn", "Glazing", "RunOver"]),
    ("3R", "LHL", 0.43982233326480086, &["Glazing", "RunOver"]),
    ("3R", "LHL", 0.8249780246442309, &["ForwardRelease", "RunOver"]),
    ("3R", "LHL", 1.2878530265750403, &["RunOver"]),
    ("3R", "LHL", 1.5793049809427733, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "LHH", 0.01862865217809093, &["QuarterTurn", "Glazing", "RunOver"]),
    ("3R", "LHH", 0.38524517325865837, &["Glazing", "RunOver"]),
    ("3R", "LHH", 0.827449203940091, &["ForwardRelease", "RunOver"]),
    ("3R", "LHH", 1.2554167872464972, &["RunOver"]),
    ("3R", "LHH", 1.5793049809427733, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "HLL", 0.3779198383613564, &["Glazing", "ForwardRelease", "RunOver"]),
    ("3R", "HLL", 0.6110384434966786, &["ForwardRelease", "RunOver"]),
    ("3R", "HLL", 1.017777060027413, &["ForwardRelease", "RunOver"]),
    ("3R", "HLL", 1.201030543250697, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "HLH", 0.3374210422324283, &["Glazing", "RunOver"]),
    ("3R", "HLH", 0.6149117736549657, &["ForwardRelease", "RunOver"]),
    ("3R", "HLH", 0.990251778430888, &["RunOver"]),
    ("3R", "HLH", 1.201030543250697, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "HHL", 0.37171975444292565, &["Glazing", "RunOver"]),
    ("3R", "HHL", 0.6167058412613139, &["ForwardRelease", "RunOver"]),
    ("3R", "HHL", 1.0102786837386626, &["ForwardRelease", "RunOver"]),
    ("3R", "HHL", 1.2122070470644184, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
    ("3R", "HHH", 0.334690403223985, &["Glazing", "RunOver"]),
    ("3R", "HHH", 0.6179282177733586, &["ForwardRelease", "RunOver"]),
    ("3R", "HHH", 0.9854483333531506, &["RunOver"]),
    ("3R", "HHH", 1.2122070470644184, &["ForwardRelease", "Constraint:landing_speed", "RunOver"]),
];
// cases/evidence-obstacle.yaml
#[rustfmt::skip]
pub(super) const OBSTACLE_EXPECTED: &[Expected] = &[
    ("1L", "LLL", 0.7941227627915869, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "LLL", 0.8747137419592526, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "LLL", 1.6040965956359015, &["Obstacle:wire fence"]),
    ("1L", "LLL", 1.6319859015157478, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "LHL", 0.7619549074366947, &["Obstacle:wire fence"]),
    ("1L", "LHL", 0.9060453831365874, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "LHL", 1.555709237848605, &["Obstacle:wire fence"]),
    ("1L", "LHL", 1.681378976325836, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLL", 0.5394911423324701, &[]),
    ("1L", "HLL", 0.7466169101288416, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLL", 1.158395633491527, &[]),
    ("1L", "HLL", 1.3476949217437084, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLL", 1.8608884815764564, &[]),
    ("1L", "HLL", 1.9956877858990882, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLH", 0.5540060295271428, &[]),
    ("1L", "HLH", 0.7071488749080533, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HLH", 1.169201382671647, &[]),
    ("1L", "HLH", 1.30879052303578, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHL", 0.5330019910626631, &[]),
    ("1L", "HHL", 0.752835776679925, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHL", 1.1509738232968303, &[]),
    ("1L", "HHL", 1.3558740221597891, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHL", 1.842631633486512, &[]),
    ("1L", "HHL", 2.016782384635405, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHH", 0.5428415742157, &[]),
    ("1L", "HHH", 0.7177511692719788, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHH", 1.1571880710732012, &[]),
    ("1L", "HHH", 1.3215140380911363, &["Obstacle:wire fence", "Obstacle:concrete headwall"]),
    ("1L", "HHH", 1.860813460092182, &[]),
    ("1L", "HHH", 1.962935726703827, &["Obstacle:wire fence"]),
    ("2R", "LLL", 0.941451768475737, &["Obstacle:concrete headwall"]),
    ("2R", "LLL", 1.1436471873682368, &["Obstacle:concrete headwall"]),
    ("2R", "LLL", 1.7376308215887433, &["Obstacle:concrete headwall"]),
    ("2R", "LLL", 1.9361166320311103, &["Obstacle:concrete headwall"]),
    ("2R", "LLH", 0.98054549286332, &["Obstacle:concrete headwall"]),
    ("2R", "LLH", 1.0721337586990562, &["Obstacle:concrete headwall"]),
    ("2R", "LLH", 1.7737241911037245, &[]),
    ("2R", "LLH", 1.862966271439492, &["Obstacle:concrete headwall"]),
    ("2R", "LHL", 0.1692714230228179, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "LHL", 0.26310465813792233, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "LHL", 0.926604098750744, &["Obstacle:concrete headwall"]),
    ("2R", "LHL", 1.1582014577998803, &["Obstacle:concrete headwall"]),
    ("2R", "LHL", 1.7206589369653633, &[]),
    ("2R", "LHL", 1.9544166957854043, &["Obstacle:concrete headwall"]),
    ("2R", "LHL", 2.6862687691280254, &[]),
    ("2R", "LHL", 2.8502130196510156, &["Obstacle:concrete headwall"]),
    ("2R", "LHH", 0.9482138471766335, &[]),
    ("2R", "LHH", 1.103942409998343, &["Obstacle:concrete headwall"]),
    ("2R", "LHH", 1.7381797354816244, &[]),
    ("2R", "LHH", 1.8998385774857853, &["Obstacle:concrete headwall"]),
    ("2R", "HLL", 0.017751837604833117, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HLL", 0.2912527356970022, &["Obstacle:concrete headwall"]),
    ("2R", "HLL", 0.6800242385536217, &[]),
    ("2R", "HLL", 0.9300495699016155, &["Obstacle:concrete headwall"]),
    ("2R", "HLL", 1.2980136861185505, &[]),
    ("2R", "HLL", 1.5470259815077712, &["Obstacle:concrete headwall"]),
    ("2R", "HLL", 2.020409676160471, &[]),
    ("2R", "HLL", 2.26906023927552, &["Obstacle:concrete headwall"]),
    ("2R", "HLH", 0.07287458234217535, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HLH", 0.22485525063790535, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HLH", 0.6895698199835564, &[]),
    ("2R", "HLH", 0.8953555415343325, &["Obstacle:concrete headwall"]),
    ("2R", "HLH", 1.3046485877988732, &[]),
    ("2R", "HLH", 1.511383196906816, &["Obstacle:concrete headwall"]),
    ("2R", "HLH", 2.0337632817159546, &[]),
    ("2R", "HLH", 2.216462690901813, &["Obstacle:concrete headwall"]),
    ("2R", "HHL", 0.01339756324198533, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HHL", 0.2961711243503019, &["Obstacle:concrete headwall"]),
    ("2R", "HHL", 0.6763828767422687, &[]),
    ("2R", "HHL", 0.9338058364678635, &["Obstacle:concrete headwall"]),
    ("2R", "HHL", 1.2933109368548052, &[]),
    ("2R", "HHL", 1.5526736135293098, &["Obstacle:concrete headwall"]),
    ("2R", "HHL", 2.0092072113416375, &[]),
    ("2R", "HHL", 2.284617490160259, &["Obstacle:concrete headwall"]),
    ("2R", "HHH", 0.05458428134413392, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HHH", 0.2401298901849406, &["QuarterTurn", "Obstacle:concrete headwall"]),
    ("2R", "HHH", 0.6824740845490042, &[]),
    ("2R", "HHH", 0.902304931517851, &["Obstacle:concrete headwall"]),
    ("2R", "HHH", 1.2966522820009045, &[]),
    ("2R", "HHH", 1.5203012971474026, &["Obstacle:concrete headwall"]),
    ("2R", "HHH", 2.015635982239494, &[]),
    ("2R", "HHH", 2.2389970826221717, &["Obstacle:concrete headwall"]),
];
// cases/evidence-curve.yaml
#[rustfmt::skip]
pub(super) const CURVE_EXPECTED: &[Expected] = &[
    ("1L", "LLL", 0.7718332684153061, &["Direction"]), // direction 12.02 deg
    ("1L", "LLL", 0.8958899232737262, &["Direction"]), // direction 11.29 deg
    ("1L", "LLL", 1.5728674477508005, &[]), // direction 7.52 deg
    ("1L", "LLL", 1.6635928409809708, &[]), // direction 7.05 deg
    ("1L", "LHL", 0.7483313021448373, &["Direction"]), // direction 12.16 deg
    ("1L", "LHL", 0.9186480153868987, &["Direction"]), // direction 11.16 deg
    ("1L", "LHL", 1.5434072421190015, &[]), // direction 7.68 deg
    ("1L", "LHL", 1.694059511590735, &[]), // direction 6.89 deg
    ("1L", "HLL", 0.5331017040837148, &["Direction"]), // direction 12.52 deg
    ("1L", "HLL", 0.7520606744314414, &["Direction"]), // direction 10.86 deg
    ("1L", "HLL", 1.153277600697621, &[]), // direction 7.97 deg
    ("1L", "HLL", 1.3530335952601604, &[]), // direction 6.62 deg
    ("1L", "HLL", 1.8505028363809755, &[]), // direction 3.52 deg
    ("1L", "HLL", 2.007463792500882, &[]), // direction 2.64 deg
    ("1L", "HLH", 0.5457575629988916, &["Direction"]), // direction 12.43 deg
    ("1L", "HLH", 0.714508910775911, &["Direction"]), // direction 11.14 deg
    ("1L", "HLH", 1.1623610125981214, &[]), // direction 7.91 deg
    ("1L", "HLH", 1.3158837897520204, &[]), // direction 6.86 deg
    ("1L", "HLH", 1.8829040135381299, &[]), // direction 3.34 deg
    ("1L", "HLH", 1.939429435190798, &[]), // direction 3.02 deg
    ("1L", "HHL", 0.5274541890828722, &["Direction"]), // direction 12.57 deg
    ("1L", "HHL", 0.7575322459517849, &["Direction"]), // direction 10.82 deg
    ("1L", "HHL", 1.1466365282166635, &[]), // direction 8.02 deg
    ("1L", "HHL", 1.3604353467510746, &[]), // direction 6.57 deg
    ("1L", "HHL", 1.835084586197165, &[]), // direction 3.61 deg
    ("1L", "HHL", 2.025664865177172, &[]), // direction 2.54 deg
    ("1L", "HHH", 0.5360507381508858, &["Direction"]), // direction 12.50 deg
    ("1L", "HHH", 0.723733281364761, &["Direction"]), // direction 11.07 deg
    ("1L", "HHH", 1.1517764786999103, &[]), // direction 7.98 deg
    ("1L", "HHH", 1.3271807117050984, &[]), // direction 6.79 deg
    ("1L", "HHH", 1.8484872123966523, &[]), // direction 3.53 deg
    ("1L", "HHH", 1.9766388485233373, &[]), // direction 2.81 deg
    ("3L", "LLL", 0.6502233146230566, &["RunOver"]), // direction 6.94 deg
    ("3L", "LLL", 1.0218076892017258, &["RunOver"]), // direction 5.19 deg
    ("3L", "LLL", 1.4296218646802117, &["RunOver"]), // direction 3.37 deg
    ("3L", "LLL", 1.8389089554500273, &["RunOver"]), // direction 1.55 deg
    ("3L", "LLL", 2.250528954182275, &["RunOver"]), // direction 0.66 deg
    ("3L", "LLH", 0.6585665110718807, &["RunOver"]), // direction 6.90 deg
    ("3L", "LLH", 0.9828712756266276, &["RunOver"]), // direction 5.37 deg
    ("3L", "LLH", 1.4303651197589307, &["RunOver"]), // direction 3.37 deg
    ("3L", "LLH", 1.804799005100787, &["RunOver"]), // direction 1.71 deg
    ("3L", "LLH", 2.250528954182275, &["RunOver"]), // direction 0.66 deg
    ("3L", "LHL", 0.6477554452991376, &["RunOver"]), // direction 6.96 deg
    ("3L", "LHL", 1.0234762229372192, &["RunOver"]), // direction 5.19 deg
    ("3L", "LHL", 1.428793857732234, &["RunOver"]), // direction 3.38 deg
    ("3L", "LHL", 1.8389735891259136, &["RunOver"]), // direction 1.55 deg
    ("3L", "LHL", 2.2543237108999947, &["RunOver"]), // direction 0.68 deg
    ("3L", "LHH", 0.6529398996130356, &["RunOver"]), // direction 6.93 deg
    ("3L", "LHH", 0.9873249696814212, &["RunOver"]), // direction 5.35 deg
    ("3L", "LHH", 1.4287970478647023, &["RunOver"]), // direction 3.38 deg
    ("3L", "LHH", 1.807176506818048, &["RunOver"]), // direction 1.70 deg
    ("3L", "LHH", 2.2543237108999947, &["RunOver"]), // direction 0.68 deg
    ("3L", "HLL", 0.14157426314285038, &["QuarterTurn", "RunOver"]), // direction 9.32 deg
    ("3L", "HLL", 0.4718968851532555, &["RunOver"]), // direction 7.15 deg
    ("3L", "HLL", 0.8140103961039371, &["RunOver"]), // direction 5.06 deg
    ("3L", "HLL", 1.0860814395213634, &["RunOver"]), // direction 3.50 deg
    ("3L", "HLL", 1.4409253560650552, &["RunOver"]), // direction 1.45 deg
    ("3L", "HLL", 1.7266329005453431, &["RunOver"]), // direction 0.51 deg
    ("3L", "HLH", 0.004687106004084784, &["QuarterTurn", "Direction", "RunOver"]), // direction 10.27 deg
    ("3L", "HLH", 0.060834641415551276, &["QuarterTurn", "RunOver"]), // direction 9.88 deg
    ("3L", "HLH", 0.475977088918517, &["RunOver"]), // direction 7.12 deg
    ("3L", "HLH", 0.7863025379388576, &["RunOver"]), // direction 5.23 deg
    ("3L", "HLH", 1.0860816482864246, &["RunOver"]), // direction 3.50 deg
    ("3L", "HLH", 1.4154341049479509, &["RunOver"]), // direction 1.61 deg
    ("3L", "HLH", 1.7266329005453431, &["RunOver"]), // direction 0.51 deg
    ("3L", "HHL", 0.13877040809884916, &["QuarterTurn", "RunOver"]), // direction 9.34 deg
    ("3L", "HHL", 0.4734316652255385, &["RunOver"]), // direction 7.14 deg
    ("3L", "HHL", 0.8125713237133175, &["RunOver"]), // direction 5.07 deg
    ("3L", "HHL", 1.088233296943568, &["RunOver"]), // direction 3.48 deg
    ("3L", "HHL", 1.4387235992762992, &["RunOver"]), // direction 1.47 deg
    ("3L", "HHL", 1.732440959468588, &["RunOver"]), // direction 0.56 deg
    ("3L", "HHL", 2.497826640204742, &[]), // direction 3.86 deg
    ("3L", "HHL", 2.5176753861797496, &[]), // direction 3.56 deg
    ("3L", "HHH", 0.002320473735161013, &["QuarterTurn", "Direction", "RunOver"]), // direction 10.29 deg
    ("3L", "HHH", 0.06586402504867203, &["QuarterTurn", "RunOver"]), // direction 9.84 deg
    ("3L", "HHH", 0.4753293068012153, &["RunOver"]), // direction 7.12 deg
    ("3L", "HHH", 0.7865768359700419, &["RunOver"]), // direction 5.22 deg
    ("3L", "HHH", 1.088233296943568, &["RunOver"]), // direction 3.48 deg
    ("3L", "HHH", 1.4148176051654644, &["RunOver"]), // direction 1.61 deg
    ("3L", "HHH", 1.732440959468588, &["RunOver"]), // direction 0.56 deg
    ("3L", "HHH", 2.4983723672768634, &[]), // direction 3.85 deg
    ("3L", "HHH", 2.5176753861797496, &[]), // direction 3.56 deg
];
