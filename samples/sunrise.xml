<?xml version="1.0" encoding="utf-8"?>
<!-- Light rig written by lightrig 0.1.0 from samples/sunrise.exr (sha256 b97206217e29763d62d9a65ad2d7058460acfb4824659e7a59f5bde374f21937) -->
<scene version="3.0.0">
    <emitter type="directional" id="light-000">
        <vector name="direction" x="-0.8009619108708754" y="-0.13761990160772294" z="-0.5826841168382372"/>
        <rgb name="irradiance" value="1.223153396806774, 1.255373047259245, 0.8753005039587988"/>
    </emitter>
    <emitter type="directional" id="light-001">
        <vector name="direction" x="-0.8038210913171568" y="-0.143694803075859" z="-0.5772551054106712"/>
        <rgb name="irradiance" value="1.1910882976564643, 1.1910882976564643, 0.9776700741524532"/>
    </emitter>
    <emitter type="directional" id="light-002">
        <vector name="direction" x="-0.8045221155204388" y="-0.13761990157787105" z="-0.5777585380833543"/>
        <rgb name="irradiance" value="1.1521508463281855, 1.1324610513692361, 1.1420076114185824"/>
    </emitter>
    <emitter type="directional" id="light-003">
        <vector name="direction" x="-0.8002639888863677" y="-0.14369480309464264" z="-0.5821763922174029"/>
        <rgb name="irradiance" value="1.211953221033703, 1.1708195291510932, 0.4211731151793049"/>
    </emitter>
    <emitter type="directional" id="light-004">
        <vector name="direction" x="-0.8023343597386661" y="-0.15581627820556107" z="-0.5761778047000005"/>
        <rgb name="irradiance" value="0.3404102726846167, 0.2596014719699638, 0.10577878532522186"/>
    </emitter>
    <emitter type="directional" id="light-005">
        <vector name="direction" x="-0.7931918289600061" y="-0.13887151847993365" z="-0.5929261537714102"/>
        <rgb name="irradiance" value="0.33658357429892705, 0.23451209854540778, 0.08042081368002098"/>
    </emitter>
    <emitter type="directional" id="light-006">
        <vector name="direction" x="-0.8073752857672476" y="-0.1238131015696027" z="-0.5769016066990718"/>
        <rgb name="irradiance" value="0.27819870679949393, 0.1838297376088645, 0.056994735979988574"/>
    </emitter>
    <emitter type="directional" id="light-007">
        <vector name="direction" x="-0.7842280868204039" y="-0.014271596464173614" z="-0.6203084953282301"/>
        <rgb name="irradiance" value="0.1419506802622396, 0.10018184037690213, 0.04074231400316953"/>
    </emitter>
    <emitter type="directional" id="light-008">
        <vector name="direction" x="-0.8710167227720679" y="-0.12363531132360008" z="-0.47544103571875584"/>
        <rgb name="irradiance" value="0.10872333587189505, 0.1011409534655765, 0.06193692798098225"/>
    </emitter>
    <emitter type="directional" id="light-009">
        <vector name="direction" x="-0.8307918916822589" y="-0.27189083259013513" z="-0.4856544119726052"/>
        <rgb name="irradiance" value="0.08847958550775395, 0.1002129180646491, 0.08300301373663867"/>
    </emitter>
    <emitter type="directional" id="light-010">
        <vector name="direction" x="-0.6993719364458356" y="-0.10753064501144756" z="-0.7066229934664058"/>
        <rgb name="irradiance" value="0.10325083682042166, 0.09575157663377803, 0.0571562055676358"/>
    </emitter>
    <emitter type="directional" id="light-011">
        <vector name="direction" x="-0.9138544550877679" y="-0.21304056067812974" z="-0.34566422207423636"/>
        <rgb name="irradiance" value="0.09215831806974062, 0.09664847847212285, 0.07451699273863296"/>
    </emitter>
    <emitter type="directional" id="light-012">
        <vector name="direction" x="-0.5895896664715482" y="-0.11375006738637133" z="-0.799653016851412"/>
        <rgb name="irradiance" value="0.10002649743261718, 0.09274891701393347, 0.05829215676768782"/>
    </emitter>
    <emitter type="directional" id="light-013">
        <vector name="direction" x="-0.717554762127666" y="-0.22162049781984114" z="-0.6603025960073112"/>
        <rgb name="irradiance" value="0.08359325361296908, 0.09214838515866441, 0.07107199979248993"/>
    </emitter>
    <emitter type="directional" id="light-014">
        <vector name="direction" x="-0.5622093021265828" y="-0.3176298250963348" z="-0.7635653179732642"/>
        <rgb name="irradiance" value="0.07737923144566634, 0.0917435881796196, 0.08707490717965878"/>
    </emitter>
    <emitter type="directional" id="light-015">
        <vector name="direction" x="-0.7067665692028607" y="-0.36354475815401127" z="-0.6068906206854405"/>
        <rgb name="irradiance" value="0.07460146631276096, 0.09015944249812496, 0.0858773982038236"/>
    </emitter>
    <emitter type="directional" id="light-016">
        <vector name="direction" x="-0.8584153931962961" y="0.007403580644732247" z="-0.5129017447009565"/>
        <rgb name="irradiance" value="0.11345554879369553, 0.07761630422142099, 0.029797463158956292"/>
    </emitter>
    <emitter type="directional" id="light-017">
        <vector name="direction" x="-0.4366619170775638" y="-0.19779946962646427" z="-0.8776113832384106"/>
        <rgb name="irradiance" value="0.07716898831557732, 0.08408941066000478, 0.07061903207478255"/>
    </emitter>
    <emitter type="directional" id="light-018">
        <vector name="direction" x="-0.9826441102903681" y="-0.181453212675549" z="-0.038539384029492224"/>
        <rgb name="irradiance" value="0.0748203984531725, 0.08031446570403347, 0.06839071104602366"/>
    </emitter>
    <emitter type="directional" id="light-019">
        <vector name="direction" x="-0.7976923070330244" y="-0.4581193236705388" z="-0.39219085733859105"/>
        <rgb name="irradiance" value="0.061853670500503555, 0.07640610294914889, 0.08033986858347805"/>
    </emitter>
    <emitter type="directional" id="light-020">
        <vector name="direction" x="-0.9037720453450463" y="-0.3740356372723758" z="-0.20807073821919148"/>
        <rgb name="irradiance" value="0.06235594136631986, 0.07633180883876205, 0.07946632472821813"/>
    </emitter>
    <emitter type="directional" id="light-021">
        <vector name="direction" x="-0.8978775432461796" y="-0.26088690376159934" z="0.3546180209463288"/>
        <rgb name="irradiance" value="0.05395784141088318, 0.07220938024007695, 0.08861779793340838"/>
    </emitter>
    <emitter type="directional" id="light-022">
        <vector name="direction" x="-0.421295670454025" y="-0.5326703919465305" z="-0.7340110432413285"/>
        <rgb name="irradiance" value="0.05271296932865731, 0.07000349866898177, 0.08611824362203653"/>
    </emitter>
    <emitter type="directional" id="light-023">
        <vector name="direction" x="-0.6196562528866343" y="-0.5614264282661561" z="-0.5484765208309306"/>
        <rgb name="irradiance" value="0.05270493857171485, 0.06955284593799788, 0.08244665361906106"/>
    </emitter>
    <emitter type="directional" id="light-024">
        <vector name="direction" x="-0.7175820971463887" y="-0.66078466179028" z="-0.2200899011715351"/>
        <rgb name="irradiance" value="0.04871997955550151, 0.06636593794571358, 0.08977471554129168"/>
    </emitter>
    <emitter type="directional" id="light-025">
        <vector name="direction" x="-0.9106896437066113" y="-0.4115465292972226" z="0.035690714043513976"/>
        <rgb name="irradiance" value="0.04850578159855116, 0.06586661224959371, 0.082269071990757"/>
    </emitter>
    <emitter type="directional" id="light-026">
        <vector name="direction" x="-0.2482052548050104" y="-0.15131616313360002" z="-0.9568163722792925"/>
        <rgb name="irradiance" value="0.05850740317431481, 0.061399695736609326, 0.05216719807574414"/>
    </emitter>
    <emitter type="directional" id="light-027">
        <vector name="direction" x="-0.7140151487956726" y="0.16060329301593682" z="-0.6814608936415433"/>
        <rgb name="irradiance" value="0.08455644144090496, 0.05611098852582988, 0.016901004148655637"/>
    </emitter>
    <emitter type="directional" id="light-028">
        <vector name="direction" x="-0.2574894001551299" y="-0.3913280773828622" z="-0.8834939414956867"/>
        <rgb name="irradiance" value="0.04529447734008408, 0.06093017221048885, 0.07501803620020249"/>
    </emitter>
    <emitter type="directional" id="light-029">
        <vector name="direction" x="0.11655309792343782" y="-0.1342660841121067" z="0.9840670678473343"/>
        <rgb name="irradiance" value="0.04846010043364039, 0.05855410319003007, 0.07102312993440692"/>
    </emitter>
    <emitter type="directional" id="light-030">
        <vector name="direction" x="0.9663264319346526" y="-0.18026540059832333" z="-0.18362356137372243"/>
        <rgb name="irradiance" value="0.04323524342645994, 0.05852263793638616, 0.08058109278062422"/>
    </emitter>
    <emitter type="directional" id="light-031">
        <vector name="direction" x="0.7638005406917668" y="-0.30845381228822033" z="0.5669788177029437"/>
        <rgb name="irradiance" value="0.032869256044956704, 0.059082894740664436, 0.10083447966862628"/>
    </emitter>
    <emitter type="directional" id="light-032">
        <vector name="direction" x="-0.42852510831011587" y="0.0926784273423005" z="-0.8987641184722281"/>
        <rgb name="irradiance" value="0.07316352285273058, 0.05299312086967759, 0.021823999868395103"/>
    </emitter>
    <emitter type="directional" id="light-033">
        <vector name="direction" x="-0.38918453371747913" y="-0.7957903441635441" z="-0.46395379818595756"/>
        <rgb name="irradiance" value="0.03895158145411882, 0.05632591235610293, 0.08631420919302547"/>
    </emitter>
    <emitter type="directional" id="light-034">
        <vector name="direction" x="0.4640381346264173" y="-0.31048182188607687" z="0.8296201829094669"/>
        <rgb name="irradiance" value="0.032189417485270884, 0.05689254702917915, 0.09701121407535783"/>
    </emitter>
    <emitter type="directional" id="light-035">
        <vector name="direction" x="-0.6927987910704677" y="-0.27833118099474624" z="0.6652530261316879"/>
        <rgb name="irradiance" value="0.040585696189462936, 0.05586317058627701, 0.07888623725930798"/>
    </emitter>
    <emitter type="directional" id="light-036">
        <vector name="direction" x="-0.28191611699953123" y="-0.32645759429973337" z="0.9021910784861139"/>
        <rgb name="irradiance" value="0.0331065243021087, 0.05599611231225082, 0.09484575855015036"/>
    </emitter>
    <emitter type="directional" id="light-037">
        <vector name="direction" x="-0.7526155823238528" y="-0.6266496234230909" z="0.20218811712617038"/>
        <rgb name="irradiance" value="0.03601602703060641, 0.05531845999907262, 0.08885069211710585"/>
    </emitter>
    <emitter type="directional" id="light-038">
        <vector name="direction" x="0.7737397921381366" y="-0.2897383023237644" z="-0.5633635151734412"/>
        <rgb name="irradiance" value="0.03232232908638109, 0.05486430980399185, 0.08953216107740951"/>
    </emitter>
    <emitter type="directional" id="light-039">
        <vector name="direction" x="0.4175792383835984" y="-0.17368268080627433" z="-0.8918867114487804"/>
        <rgb name="irradiance" value="0.042500882829717715, 0.0541674709178678, 0.0660901347707815"/>
    </emitter>
    <emitter type="directional" id="light-040">
        <vector name="direction" x="-0.010796267505590804" y="-0.1775480709179053" z="-0.9840529066677656"/>
        <rgb name="irradiance" value="0.04562223739772909, 0.05381626390137903, 0.054565235125823126"/>
    </emitter>
    <emitter type="directional" id="light-041">
        <vector name="direction" x="0.6943297662626196" y="0.07863523399140276" z="0.7153479402757886"/>
        <rgb name="irradiance" value="0.06514197274699185, 0.049997865805610005, 0.01964356245948988"/>
    </emitter>
    <emitter type="directional" id="light-042">
        <vector name="direction" x="0.9562240755717958" y="-0.08890625102986266" z="0.278803148878702"/>
        <rgb name="irradiance" value="0.049851755530034715, 0.05090490932288118, 0.05194747210257941"/>
    </emitter>
    <emitter type="directional" id="light-043">
        <vector name="direction" x="-0.9113724761734867" y="0.2643009538746004" z="-0.31550786908472434"/>
        <rgb name="irradiance" value="0.06939838339508762, 0.04873175000948544, 0.013361957776390857"/>
    </emitter>
    <emitter type="directional" id="light-044">
        <vector name="direction" x="0.12020196577936546" y="-0.38761821670140967" z="-0.9139494545673711"/>
        <rgb name="irradiance" value="0.0347198065373228, 0.05185475752722134, 0.07661285143754058"/>
    </emitter>
    <emitter type="directional" id="light-045">
        <vector name="direction" x="-0.47192126818868757" y="-0.6651642433467475" z="0.5786595251131096"/>
        <rgb name="irradiance" value="0.025296952932473145, 0.051294795621032535, 0.10601853206263517"/>
    </emitter>
    <emitter type="directional" id="light-046">
        <vector name="direction" x="0.8935062998764114" y="-0.4196822139517851" z="0.15972893092265014"/>
        <rgb name="irradiance" value="0.024343964376547494, 0.05070339053258522, 0.09949930867571367"/>
    </emitter>
    <emitter type="directional" id="light-047">
        <vector name="direction" x="0.5569050442890945" y="-0.7252386200870337" z="0.4048280074051411"/>
        <rgb name="irradiance" value="0.020110429286559848, 0.049859752820509154, 0.11836861040822018"/>
    </emitter>
    <emitter type="directional" id="light-048">
        <vector name="direction" x="-0.4390414373628639" y="-0.897941486564899" z="-0.03071974908702702"/>
        <rgb name="irradiance" value="0.030087494416535365, 0.04956254985491475, 0.08883043001003028"/>
    </emitter>
    <emitter type="directional" id="light-049">
        <vector name="direction" x="0.7038205774776106" y="-0.685750920788718" z="-0.18542456513770741"/>
        <rgb name="irradiance" value="0.020533376785486276, 0.04974642680297319, 0.11495730571366385"/>
    </emitter>
    <emitter type="directional" id="light-050">
        <vector name="direction" x="0.10034272330606747" y="-0.9416823590856582" z="-0.3211941351681123"/>
        <rgb name="irradiance" value="0.026143692241553815, 0.049476823630782006, 0.10106850813600193"/>
    </emitter>
    <emitter type="directional" id="light-051">
        <vector name="direction" x="0.12154135831070233" y="-0.5974645884609967" z="0.7926309126921062"/>
        <rgb name="irradiance" value="0.020797918317083202, 0.04913023988778012, 0.11040036004477613"/>
    </emitter>
    <emitter type="directional" id="light-052">
        <vector name="direction" x="-0.05374772634898034" y="-0.6702256989433912" z="-0.7402085479026554"/>
        <rgb name="irradiance" value="0.03173041070692648, 0.04877394209818708, 0.07988204360533095"/>
    </emitter>
    <emitter type="directional" id="light-053">
        <vector name="direction" x="0.4399648344283761" y="-0.5972695788085111" z="-0.6705967452175079"/>
        <rgb name="irradiance" value="0.02323576629131982, 0.04681774365424281, 0.09443896124555641"/>
    </emitter>
    <emitter type="directional" id="light-054">
        <vector name="direction" x="0.02648742966366166" y="-0.9475678960942502" z="0.31845486079086444"/>
        <rgb name="irradiance" value="0.020945064802457315, 0.04442309618368503, 0.09927693234070371"/>
    </emitter>
    <emitter type="directional" id="light-055">
        <vector name="direction" x="-0.34050080766103963" y="0.9347275698993986" z="0.10170334336758319"/>
        <rgb name="irradiance" value="0.04538500392420531, 0.04127561531946737, 0.005241369617431605"/>
    </emitter>
    <emitter type="directional" id="light-056">
        <vector name="direction" x="0.7890016945681498" y="0.13150135570502305" z="-0.6001530799857058"/>
        <rgb name="irradiance" value="0.046809731296117874, 0.03899092136797019, 0.02078031508586223"/>
    </emitter>
    <emitter type="directional" id="light-057">
        <vector name="direction" x="-0.9258253653824023" y="0.3171392678300057" z="0.2055968813352705"/>
        <rgb name="irradiance" value="0.049430209346652675, 0.03896991817574753, 0.010693040795821129"/>
    </emitter>
    <emitter type="directional" id="light-058">
        <vector name="direction" x="-0.4291448233569331" y="0.6169602972450452" z="-0.6596928923440454"/>
        <rgb name="irradiance" value="0.04782109607983597, 0.03921725293278545, 0.007570327091763951"/>
    </emitter>
    <emitter type="directional" id="light-059">
        <vector name="direction" x="0.10616397136994594" y="0.21278115523275448" z="-0.9713152892654249"/>
        <rgb name="irradiance" value="0.04805608484460212, 0.03688994772940766, 0.012857094345674919"/>
    </emitter>
    <emitter type="directional" id="light-060">
        <vector name="direction" x="-0.540543051312609" y="0.28397366512569877" z="0.7919420226208049"/>
        <rgb name="irradiance" value="0.043412037627844, 0.035666204541517914, 0.011789037418395112"/>
    </emitter>
    <emitter type="directional" id="light-061">
        <vector name="direction" x="0.2176638125112734" y="0.544641528342656" z="0.8099309046626343"/>
        <rgb name="irradiance" value="0.042140304881651006, 0.03437089478043411, 0.008661597820515296"/>
    </emitter>
    <emitter type="directional" id="light-062">
        <vector name="direction" x="0.8469642641626478" y="0.5007568799429489" z="0.17858914418639163"/>
        <rgb name="irradiance" value="0.04285497011836481, 0.03314902849549061, 0.008946852090809799"/>
    </emitter>
    <emitter type="directional" id="light-063">
        <vector name="direction" x="0.34820794619945034" y="0.7613446143277445" z="-0.5469054803507631"/>
        <rgb name="irradiance" value="0.034804711424006124, 0.03543804835426551, 0.005958329288374111"/>
    </emitter>
</scene>
