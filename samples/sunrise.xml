<?xml version="1.0" encoding="utf-8"?>
<!-- Light rig written by lightrig 0.1.0 from samples/sunrise.exr (sha256 b97206217e29763d62d9a65ad2d7058460acfb4824659e7a59f5bde374f21937) -->
<scene version="3.0.0">
    <emitter type="directional" id="light-000">
        <vector name="direction" x="-0.8009619108706921" y="-0.13761990160772308" z="-0.5826841168384891"/>
        <rgb name="irradiance" value="1.223153396806774, 1.255373047259245, 0.8753005048256645"/>
    </emitter>
    <emitter type="directional" id="light-001">
        <vector name="direction" x="-0.8048598503685019" y="-0.13756332804786778" z="-0.5773014394934308"/>
        <rgb name="irradiance" value="1.2502512160592452, 1.1873009473099965, 1.1499893584966978"/>
    </emitter>
    <emitter type="directional" id="light-002">
        <vector name="direction" x="-0.8039175770225603" y="-0.1436950177088948" z="-0.5771206730310535"/>
        <rgb name="irradiance" value="1.2064854960843716, 1.2012785734206406, 0.9806670763090705"/>
    </emitter>
    <emitter type="directional" id="light-003">
        <vector name="direction" x="-0.8002639888716033" y="-0.1436948030759051" z="-0.5821763922423232"/>
        <rgb name="irradiance" value="1.2119532088193454, 1.1708195278442346, 0.42117311431243926"/>
    </emitter>
    <emitter type="directional" id="light-004">
        <vector name="direction" x="-0.8038200794727365" y="-0.16308397539606323" z="-0.572081197738101"/>
        <rgb name="irradiance" value="0.27784458031753406, 0.21068113597255478, 0.08237998601757189"/>
    </emitter>
    <emitter type="directional" id="light-005">
        <vector name="direction" x="-0.80943998645302" y="-0.10727558329883781" z="-0.5773204115210452"/>
        <rgb name="irradiance" value="0.223677707426475, 0.1658373520559254, 0.06894290885443671"/>
    </emitter>
    <emitter type="directional" id="light-006">
        <vector name="direction" x="-0.790275259556931" y="-0.13086697907049583" z="-0.5986141060158771"/>
        <rgb name="irradiance" value="0.21050939505857047, 0.15300018856671865, 0.0560837881443319"/>
    </emitter>
    <emitter type="directional" id="light-007">
        <vector name="direction" x="-0.7867209426829034" y="-0.15737567829265284" z="-0.5969112616009612"/>
        <rgb name="irradiance" value="0.189454889245666, 0.13712500764903696, 0.05720039000728033"/>
    </emitter>
    <emitter type="directional" id="light-008">
        <vector name="direction" x="-0.7024566606780146" y="-0.14712322305404257" z="-0.6963543617349455"/>
        <rgb name="irradiance" value="0.12121765260780382, 0.12226374609384416, 0.08171444676383649"/>
    </emitter>
    <emitter type="directional" id="light-009">
        <vector name="direction" x="-0.867178357329123" y="-0.12435447331444821" z="-0.482221589672891"/>
        <rgb name="irradiance" value="0.11246203875836636, 0.10334207818809094, 0.06275552362350566"/>
    </emitter>
    <emitter type="directional" id="light-010">
        <vector name="direction" x="-0.5912100855004911" y="-0.08745270830680213" z="-0.8017622207439731"/>
        <rgb name="irradiance" value="0.11701480734959968, 0.1020837668707741, 0.059524423296159486"/>
    </emitter>
    <emitter type="directional" id="light-011">
        <vector name="direction" x="-0.8492068587358924" y="0.025570351592240356" z="-0.5274408670129449"/>
        <rgb name="irradiance" value="0.138856159624293, 0.0930904605808968, 0.034024778717001256"/>
    </emitter>
    <emitter type="directional" id="light-012">
        <vector name="direction" x="-0.7225697961989749" y="-0.33412881926368326" z="-0.6051866007756855"/>
        <rgb name="irradiance" value="0.0848388600710327, 0.10147954448325582, 0.09266212820050798"/>
    </emitter>
    <emitter type="directional" id="light-013">
        <vector name="direction" x="-0.4365166158975682" y="-0.19986142899533982" z="-0.8772164232646787"/>
        <rgb name="irradiance" value="0.09104234576310166, 0.09793308591643649, 0.08201787832558595"/>
    </emitter>
    <emitter type="directional" id="light-014">
        <vector name="direction" x="-0.5936999443265699" y="-0.29866713006640755" z="-0.7472070138352044"/>
        <rgb name="irradiance" value="0.0836485150936382, 0.09815177157400812, 0.08976949945155129"/>
    </emitter>
    <emitter type="directional" id="light-015">
        <vector name="direction" x="-0.9743038192115259" y="-0.22473527999173373" z="-0.015037346736422643"/>
        <rgb name="irradiance" value="0.084139231783957, 0.09720730092270846, 0.09167239209270543"/>
    </emitter>
    <emitter type="directional" id="light-016">
        <vector name="direction" x="-0.8330787348697809" y="-0.2932851841413703" z="-0.4690027955896723"/>
        <rgb name="irradiance" value="0.0836592236331255, 0.0968976734785393, 0.08341457122564952"/>
    </emitter>
    <emitter type="directional" id="light-017">
        <vector name="direction" x="-0.7518006809005201" y="0.00944341105172299" z="-0.6593228027189887"/>
        <rgb name="irradiance" value="0.12931900342054994, 0.0880003967717352, 0.03357925747509561"/>
    </emitter>
    <emitter type="directional" id="light-018">
        <vector name="direction" x="-0.9155881675936265" y="-0.1875865936030947" z="-0.3556818483742637"/>
        <rgb name="irradiance" value="0.08455863231001884, 0.08642691157533548, 0.06291527456336786"/>
    </emitter>
    <emitter type="directional" id="light-019">
        <vector name="direction" x="-0.9089098182390815" y="-0.34276941831689306" z="-0.2374701416500586"/>
        <rgb name="irradiance" value="0.06746950063086922, 0.08052853640533524, 0.07971616784963202"/>
    </emitter>
    <emitter type="directional" id="light-020">
        <vector name="direction" x="-0.7851932003606945" y="-0.48442310748165607" z="-0.3857536662757025"/>
        <rgb name="irradiance" value="0.06263658471876692, 0.07832895343693212, 0.08467158810583532"/>
    </emitter>
    <emitter type="directional" id="light-021">
        <vector name="direction" x="-0.6087773440557629" y="-0.5543194413264325" z="-0.5675562547730078"/>
        <rgb name="irradiance" value="0.05775610558155818, 0.07605022653948262, 0.0898106910239821"/>
    </emitter>
    <emitter type="directional" id="light-022">
        <vector name="direction" x="-0.21647268471339903" y="-0.1516939456165684" z="-0.9644317101984209"/>
        <rgb name="irradiance" value="0.07010266659643369, 0.07454383147096867, 0.06409204636526838"/>
    </emitter>
    <emitter type="directional" id="light-023">
        <vector name="direction" x="-0.8967013080051051" y="-0.26964234718357166" z="0.3510267352029868"/>
        <rgb name="irradiance" value="0.05645848380309759, 0.07554672636253108, 0.0937007325446314"/>
    </emitter>
    <emitter type="directional" id="light-024">
        <vector name="direction" x="-0.4369456119232524" y="-0.49024173685398564" z="-0.7541495684991154"/>
        <rgb name="irradiance" value="0.05719004371099278, 0.07442787461630908, 0.08785364744319889"/>
    </emitter>
    <emitter type="directional" id="light-025">
        <vector name="direction" x="0.07837146116638373" y="-0.2506205085528609" z="-0.9649079099931513"/>
        <rgb name="irradiance" value="0.054376600042958495, 0.07089806160164111, 0.08562592673692286"/>
    </emitter>
    <emitter type="directional" id="light-026">
        <vector name="direction" x="0.7470353824427776" y="-0.2897279987596941" z="0.5983275224434152"/>
        <rgb name="irradiance" value="0.04117293810137674, 0.07012602583207209, 0.11547539378609294"/>
    </emitter>
    <emitter type="directional" id="light-027">
        <vector name="direction" x="-0.8642882534303606" y="-0.500364974575363" z="-0.05138781178930533"/>
        <rgb name="irradiance" value="0.051310059910482146, 0.06932445498101485, 0.08854976407072414"/>
    </emitter>
    <emitter type="directional" id="light-028">
        <vector name="direction" x="0.9684598433321014" y="-0.16992028852914787" z="-0.18224331921728287"/>
        <rgb name="irradiance" value="0.04962013515078557, 0.06480628286974764, 0.08687776136351114"/>
    </emitter>
    <emitter type="directional" id="light-029">
        <vector name="direction" x="-0.23040901437368252" y="-0.40424948379846215" z="-0.88515198748239"/>
        <rgb name="irradiance" value="0.04745390223095013, 0.06471161260288708, 0.08168581437796725"/>
    </emitter>
    <emitter type="directional" id="light-030">
        <vector name="direction" x="-0.6951716719114893" y="-0.2719856754097916" z="0.6654022384570584"/>
        <rgb name="irradiance" value="0.04562933191134931, 0.06289529325349943, 0.08849602471887469"/>
    </emitter>
    <emitter type="directional" id="light-031">
        <vector name="direction" x="0.4268872914923218" y="-0.28464132500958417" z="0.85833941798052"/>
        <rgb name="irradiance" value="0.03798427505635656, 0.06201578167397362, 0.10042735533892681"/>
    </emitter>
    <emitter type="directional" id="light-032">
        <vector name="direction" x="-0.6502238179058893" y="-0.7143442150486617" z="-0.2586915712859623"/>
        <rgb name="irradiance" value="0.044220719557125504, 0.06117055416962224, 0.08622108394364514"/>
    </emitter>
    <emitter type="directional" id="light-033">
        <vector name="direction" x="0.06815094232916949" y="-0.09782256119877053" z="0.9928676626722006"/>
        <rgb name="irradiance" value="0.051526087283157815, 0.058852652746773405, 0.06529767458135965"/>
    </emitter>
    <emitter type="directional" id="light-034">
        <vector name="direction" x="-0.3150056265485509" y="-0.7893916647843744" z="-0.5269082034014166"/>
        <rgb name="irradiance" value="0.04049982661207981, 0.05933423062145305, 0.09253165316768217"/>
    </emitter>
    <emitter type="directional" id="light-035">
        <vector name="direction" x="0.4331586929322955" y="-0.19013438126614676" z="-0.8810348822820383"/>
        <rgb name="irradiance" value="0.044635631760511815, 0.0577512111026254, 0.07263901726062902"/>
    </emitter>
    <emitter type="directional" id="light-036">
        <vector name="direction" x="0.9566383142996477" y="-0.06330530310430614" z="0.2843159760069779"/>
        <rgb name="irradiance" value="0.05677704758399128, 0.055372275462983636, 0.0522080963618454"/>
    </emitter>
    <emitter type="directional" id="light-037">
        <vector name="direction" x="0.7796703159221455" y="-0.24703550094062432" z="-0.5754021721760151"/>
        <rgb name="irradiance" value="0.03689056585736007, 0.05726761822816047, 0.08709082441107557"/>
    </emitter>
    <emitter type="directional" id="light-038">
        <vector name="direction" x="-0.7529556084576331" y="-0.6177538462528235" z="0.22679955275978422"/>
        <rgb name="irradiance" value="0.03630763541674016, 0.056116045761539425, 0.09073451887996854"/>
    </emitter>
    <emitter type="directional" id="light-039">
        <vector name="direction" x="-0.2834023700037103" y="-0.3494306247488872" z="0.8930740927626791"/>
        <rgb name="irradiance" value="0.03271674417140775, 0.055276632054397985, 0.09540286774999865"/>
    </emitter>
    <emitter type="directional" id="light-040">
        <vector name="direction" x="0.004183559375849847" y="-0.6336088623967762" z="-0.7736422347074984"/>
        <rgb name="irradiance" value="0.034507806660200376, 0.05393316783510255, 0.08910701454249659"/>
    </emitter>
    <emitter type="directional" id="light-041">
        <vector name="direction" x="0.8858875277901758" y="-0.4285467162233354" z="0.1776260119464671"/>
        <rgb name="irradiance" value="0.025827993510244444, 0.05417948637305655, 0.10707453545555401"/>
    </emitter>
    <emitter type="directional" id="light-042">
        <vector name="direction" x="-0.39228463152962817" y="0.15358888099634144" z="-0.906930660800458"/>
        <rgb name="irradiance" value="0.0644856427944344, 0.0464317525373988, 0.017041023982999243"/>
    </emitter>
    <emitter type="directional" id="light-043">
        <vector name="direction" x="0.5548849950461978" y="-0.7340393896058471" z="0.3915211575121534"/>
        <rgb name="irradiance" value="0.019815015143024587, 0.0493181354225789, 0.11765035781825892"/>
    </emitter>
    <emitter type="directional" id="light-044">
        <vector name="direction" x="-0.3939414069754976" y="-0.918736074635908" z="-0.027095996618850166"/>
        <rgb name="irradiance" value="0.028730175266292172, 0.04845973860955632, 0.08872115141330973"/>
    </emitter>
    <emitter type="directional" id="light-045">
        <vector name="direction" x="0.13352637018143584" y="-0.6029119569342246" z="0.7865544359114085"/>
        <rgb name="irradiance" value="0.020537408731922367, 0.04861637327003791, 0.10962409347230087"/>
    </emitter>
    <emitter type="directional" id="light-046">
        <vector name="direction" x="0.719554718023651" y="-0.6584665753974067" z="-0.22059641169863978"/>
        <rgb name="irradiance" value="0.02008585361612144, 0.04838208225980334, 0.11059985472897317"/>
    </emitter>
    <emitter type="directional" id="light-047">
        <vector name="direction" x="0.43630180734067175" y="-0.5805355172564756" z="-0.6874730875569022"/>
        <rgb name="irradiance" value="0.023591676940954064, 0.04699358411052885, 0.09364879945109657"/>
    </emitter>
    <emitter type="directional" id="light-048">
        <vector name="direction" x="0.6817005770289091" y="0.13837167055115043" z="0.7184271738091039"/>
        <rgb name="irradiance" value="0.060475831024752714, 0.0442101231257769, 0.011826729694341448"/>
    </emitter>
    <emitter type="directional" id="light-049">
        <vector name="direction" x="-0.45829072421747186" y="-0.6891899901249774" z="0.5612368213221214"/>
        <rgb name="irradiance" value="0.022796600113005938, 0.046656958964596415, 0.0975473038671491"/>
    </emitter>
    <emitter type="directional" id="light-050">
        <vector name="direction" x="-0.6935666883261102" y="0.27345967197148374" z="-0.6664720974276422"/>
        <rgb name="irradiance" value="0.061966608835264, 0.04337541985049676, 0.011410790146796041"/>
    </emitter>
    <emitter type="directional" id="light-051">
        <vector name="direction" x="0.16964659824928005" y="-0.9437907558870096" z="-0.28368828104924376"/>
        <rgb name="irradiance" value="0.02289406371157259, 0.044914858908210585, 0.09466866144000644"/>
    </emitter>
    <emitter type="directional" id="light-052">
        <vector name="direction" x="-0.9606660695809991" y="0.16639861538681958" z="-0.2223335412238651"/>
        <rgb name="irradiance" value="0.0603702262471117, 0.041819797601661726, 0.013658162054649727"/>
    </emitter>
    <emitter type="directional" id="light-053">
        <vector name="direction" x="0.03692616893647335" y="-0.9442595542081258" z="0.3271243682979715"/>
        <rgb name="irradiance" value="0.018575226258569093, 0.03957328061263816, 0.08879944360330388"/>
    </emitter>
    <emitter type="directional" id="light-054">
        <vector name="direction" x="0.11416402400202942" y="0.22539420606726007" z="-0.9675556973606085"/>
        <rgb name="irradiance" value="0.04535522759014205, 0.03532969527397414, 0.012707816547232745"/>
    </emitter>
    <emitter type="directional" id="light-055">
        <vector name="direction" x="-0.880966455617391" y="0.3583011457574565" z="0.30906050059142975"/>
        <rgb name="irradiance" value="0.04150950296024933, 0.033117644092013336, 0.00821023872231623"/>
    </emitter>
    <emitter type="directional" id="light-056">
        <vector name="direction" x="0.7611246598076938" y="0.22278314662732993" z="-0.6091444178611898"/>
        <rgb name="irradiance" value="0.03731034251421678, 0.02989303648677116, 0.010966744665808664"/>
    </emitter>
    <emitter type="directional" id="light-057">
        <vector name="direction" x="-0.47350512664076533" y="0.36448745331936455" z="0.801836511651644"/>
        <rgb name="irradiance" value="0.03670636273957844, 0.030224305188238355, 0.007724299870379299"/>
    </emitter>
    <emitter type="directional" id="light-058">
        <vector name="direction" x="0.7939165385193642" y="0.5876522428908384" z="0.15608129705636734"/>
        <rgb name="irradiance" value="0.03686328712493672, 0.029552353121221668, 0.008050862522519894"/>
    </emitter>
    <emitter type="directional" id="light-059">
        <vector name="direction" x="-0.24561490546616468" y="0.9568265495734803" z="0.15542288198381568"/>
        <rgb name="irradiance" value="0.03161530634690884, 0.02985010054186058, 0.0035861757132320616"/>
    </emitter>
    <emitter type="directional" id="light-060">
        <vector name="direction" x="-0.26557398355175127" y="0.7420034956112788" z="-0.6155495688903511"/>
        <rgb name="irradiance" value="0.032887208360528414, 0.028316536001898648, 0.004558748432965041"/>
    </emitter>
    <emitter type="directional" id="light-061">
        <vector name="direction" x="-0.7816480127747538" y="0.5671832961698055" z="-0.25947927214178945"/>
        <rgb name="irradiance" value="0.031750267641597905, 0.02567670796673801, 0.0050650911123430835"/>
    </emitter>
    <emitter type="directional" id="light-062">
        <vector name="direction" x="0.2360566517606037" y="0.5964540831338214" z="0.7671504310580589"/>
        <rgb name="irradiance" value="0.030183075601203868, 0.02498644301144397, 0.006654244964055019"/>
    </emitter>
    <emitter type="directional" id="light-063">
        <vector name="direction" x="0.3778884784292462" y="0.7708066090760253" z="-0.5128912840701708"/>
        <rgb name="irradiance" value="0.02472790158230108, 0.025812456910635925, 0.004308725375682071"/>
    </emitter>
</scene>
