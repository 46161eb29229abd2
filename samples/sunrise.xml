<?xml version="1.0" encoding="utf-8"?>
<!-- Light rig written by lightrig 0.1.0 from samples/sunrise.exr (sha256 b97206217e29763d62d9a65ad2d7058460acfb4824659e7a59f5bde374f21937) -->
<scene version="3.0.0">
    <emitter type="directional" id="light-000">
        <vector name="direction" x="-0.8009039617067379" y="-0.13749835211287856" z="-0.5827924564445692"/>
        <rgb name="irradiance" value="1.2571727207739616, 1.279389980855389, 0.8825130493749338"/>
    </emitter>
    <emitter type="directional" id="light-001">
        <vector name="direction" x="-0.8048691304905004" y="-0.13755950544513162" z="-0.5772894120327832"/>
        <rgb name="irradiance" value="1.251250172140495, 1.1880468111908595, 1.1502688387663644"/>
    </emitter>
    <emitter type="directional" id="light-002">
        <vector name="direction" x="-0.8039175770225603" y="-0.1436950177088948" z="-0.5771206730310535"/>
        <rgb name="irradiance" value="1.2064854960843716, 1.2012785734206406, 0.9806670763090705"/>
    </emitter>
    <emitter type="directional" id="light-003">
        <vector name="direction" x="-0.8001011089046991" y="-0.14392579926500937" z="-0.5823431804661228"/>
        <rgb name="irradiance" value="1.2765755853446594, 1.2125113836670178, 0.4340715322076128"/>
    </emitter>
    <emitter type="directional" id="light-004">
        <vector name="direction" x="-0.8025222339263688" y="-0.16297148721307542" z="-0.5739323639675576"/>
        <rgb name="irradiance" value="0.2820132441909042, 0.21398240758366768, 0.08408284713021684"/>
    </emitter>
    <emitter type="directional" id="light-005">
        <vector name="direction" x="-0.7882927173769257" y="-0.14032590137400267" z="-0.5990853304280417"/>
        <rgb name="irradiance" value="0.26641310191359197, 0.1922022588348687, 0.07281707537788382"/>
    </emitter>
    <emitter type="directional" id="light-006">
        <vector name="direction" x="-0.8063978979771833" y="-0.10631030720308224" z="-0.5817392446108192"/>
        <rgb name="irradiance" value="0.23101958670390688, 0.17145563393173022, 0.07153654245049214"/>
    </emitter>
    <emitter type="directional" id="light-007">
        <vector name="direction" x="-0.7103446243451083" y="-0.11060884978633978" z="-0.6951087663185883"/>
        <rgb name="irradiance" value="0.1247427091297245, 0.11605185613507281, 0.06963384556789157"/>
    </emitter>
    <emitter type="directional" id="light-008">
        <vector name="direction" x="-0.8483946088114105" y="0.001537964669966525" z="-0.5293620900710666"/>
        <rgb name="irradiance" value="0.14404018471090616, 0.09939439511398915, 0.03863864718398643"/>
    </emitter>
    <emitter type="directional" id="light-009">
        <vector name="direction" x="-0.861550432187549" y="-0.14020274441776467" z="-0.48792831774265216"/>
        <rgb name="irradiance" value="0.10476834578980118, 0.09938183219540751, 0.0630628369368043"/>
    </emitter>
    <emitter type="directional" id="light-010">
        <vector name="direction" x="-0.8213015245908828" y="-0.30500284916288894" z="-0.48211727588545444"/>
        <rgb name="irradiance" value="0.0842407348642074, 0.0982380999445471, 0.0856821300746417"/>
    </emitter>
    <emitter type="directional" id="light-011">
        <vector name="direction" x="-0.5821731782099856" y="-0.05932446866428509" z="-0.8108976495160066"/>
        <rgb name="irradiance" value="0.1125479239673021, 0.09260182537831402, 0.05019607318188023"/>
    </emitter>
    <emitter type="directional" id="light-012">
        <vector name="direction" x="-0.7258268909473364" y="-0.2679435031615727" z="-0.6335468439596457"/>
        <rgb name="irradiance" value="0.08195407485548488, 0.09454869832294462, 0.07859482548028124"/>
    </emitter>
    <emitter type="directional" id="light-013">
        <vector name="direction" x="-0.6096270354262041" y="-0.2504765373968928" z="-0.7520747182900915"/>
        <rgb name="irradiance" value="0.08228085581104568, 0.09425719374445081, 0.08006798574703947"/>
    </emitter>
    <emitter type="directional" id="light-014">
        <vector name="direction" x="-0.9791192746737765" y="-0.20213921282375377" z="-0.021568138568062417"/>
        <rgb name="irradiance" value="0.07943984246742648, 0.08887472635296853, 0.08016322987752511"/>
    </emitter>
    <emitter type="directional" id="light-015">
        <vector name="direction" x="-0.755554131884038" y="0.06720924358220268" z="-0.651629397257418"/>
        <rgb name="irradiance" value="0.1231619383231274, 0.08029941356043398, 0.02713934954381884"/>
    </emitter>
    <emitter type="directional" id="light-016">
        <vector name="direction" x="-0.4528598996874471" y="-0.21558857375454396" z="-0.8651239669096891"/>
        <rgb name="irradiance" value="0.07636934312510349, 0.08443332931976821, 0.07274349695587008"/>
    </emitter>
    <emitter type="directional" id="light-017">
        <vector name="direction" x="-0.6759943703016521" y="-0.4513461168289923" z="-0.5825103382291703"/>
        <rgb name="irradiance" value="0.06757889534514849, 0.08450479946784527, 0.08901236311704155"/>
    </emitter>
    <emitter type="directional" id="light-018">
        <vector name="direction" x="-0.9187913608583045" y="-0.14899476489116736" z="-0.3655447923950916"/>
        <rgb name="irradiance" value="0.08374416091291133, 0.07909454353030065, 0.05215493643442087"/>
    </emitter>
    <emitter type="directional" id="light-019">
        <vector name="direction" x="-0.483550894105653" y="-0.43936336059628556" z="-0.7570590268764793"/>
        <rgb name="irradiance" value="0.06112230764686384, 0.07729196389444319, 0.085829210396377"/>
    </emitter>
    <emitter type="directional" id="light-020">
        <vector name="direction" x="-0.9108453546752667" y="-0.29932604129023177" z="-0.28419123996352535"/>
        <rgb name="irradiance" value="0.06650882344776485, 0.07716122483895581, 0.0709660201830092"/>
    </emitter>
    <emitter type="directional" id="light-021">
        <vector name="direction" x="-0.31013440478891807" y="-0.07663578624227967" z="-0.9475988640945341"/>
        <rgb name="irradiance" value="0.07987122026497204, 0.07277038852938461, 0.05028949220534184"/>
    </emitter>
    <emitter type="directional" id="light-022">
        <vector name="direction" x="-0.81291499336242" y="-0.47144115304552864" z="-0.34192463026474035"/>
        <rgb name="irradiance" value="0.057019023172935196, 0.07099519762958614, 0.0765798830360411"/>
    </emitter>
    <emitter type="directional" id="light-023">
        <vector name="direction" x="-0.2450742729115684" y="-0.36750833015066725" z="-0.8971489441707738"/>
        <rgb name="irradiance" value="0.05226105165153435, 0.06983765488548911, 0.08450402456726493"/>
    </emitter>
    <emitter type="directional" id="light-024">
        <vector name="direction" x="-0.029613227272909437" y="-0.19481074968546658" z="-0.98039371100465"/>
        <rgb name="irradiance" value="0.05737694476088587, 0.06852814605855054, 0.07161322623012405"/>
    </emitter>
    <emitter type="directional" id="light-025">
        <vector name="direction" x="0.2842140507918279" y="-0.272856250239117" z="0.9191147045053456"/>
        <rgb name="irradiance" value="0.04272871513466669, 0.06867794647357618, 0.11033448462688267"/>
    </emitter>
    <emitter type="directional" id="light-026">
        <vector name="direction" x="-0.8749193533484154" y="-0.22424190701430322" z="0.42922219452747234"/>
        <rgb name="irradiance" value="0.05157055709152256, 0.0683201529463293, 0.08275589597725486"/>
    </emitter>
    <emitter type="directional" id="light-027">
        <vector name="direction" x="-0.9022170922544736" y="-0.42265235811145074" z="-0.08584464238793724"/>
        <rgb name="irradiance" value="0.05212156772118565, 0.06819724725339263, 0.08013870889352952"/>
    </emitter>
    <emitter type="directional" id="light-028">
        <vector name="direction" x="0.6597322111629927" y="-0.28830744885859233" z="0.6939972798841784"/>
        <rgb name="irradiance" value="0.0383134468476222, 0.06440883038234745, 0.10542707172372835"/>
    </emitter>
    <emitter type="directional" id="light-029">
        <vector name="direction" x="-0.8592083495704996" y="-0.45593815834613644" z="0.23212369071740946"/>
        <rgb name="irradiance" value="0.04274688439113088, 0.06185874815433287, 0.08863927873667968"/>
    </emitter>
    <emitter type="directional" id="light-030">
        <vector name="direction" x="-0.5917436996820631" y="-0.41090213150679844" z="0.6935407934719876"/>
        <rgb name="irradiance" value="0.034835339404594504, 0.0602544988816519, 0.10456536735698446"/>
    </emitter>
    <emitter type="directional" id="light-031">
        <vector name="direction" x="0.32922168854887385" y="-0.16508424085005496" z="-0.9297097790235345"/>
        <rgb name="irradiance" value="0.04886012997903882, 0.059296326071725615, 0.06833833658368155"/>
    </emitter>
    <emitter type="directional" id="light-032">
        <vector name="direction" x="0.895284875939444" y="-0.12869531871744433" z="0.4265002999463303"/>
        <rgb name="irradiance" value="0.05098831667855392, 0.05741179232116325, 0.06541095768518025"/>
    </emitter>
    <emitter type="directional" id="light-033">
        <vector name="direction" x="-0.15813509512629748" y="-0.27658467365053513" z="0.9478893448029806"/>
        <rgb name="irradiance" value="0.035203678805143565, 0.05888957455215789, 0.09616707186543563"/>
    </emitter>
    <emitter type="directional" id="light-034">
        <vector name="direction" x="0.9790638800454001" y="-0.20062919899966533" z="0.03437794786195425"/>
        <rgb name="irradiance" value="0.0418127006456728, 0.057363118206889184, 0.08150611375211436"/>
    </emitter>
    <emitter type="directional" id="light-035">
        <vector name="direction" x="-0.4711367906926935" y="-0.6711246520887066" z="-0.5723825869246911"/>
        <rgb name="irradiance" value="0.04004414615793067, 0.0552362759425313, 0.07474068847802208"/>
    </emitter>
    <emitter type="directional" id="light-036">
        <vector name="direction" x="-0.6601486573197656" y="-0.6548734329866073" z="-0.36789201813473194"/>
        <rgb name="irradiance" value="0.040760535920304576, 0.05511207657281371, 0.07174696430100239"/>
    </emitter>
    <emitter type="directional" id="light-037">
        <vector name="direction" x="-0.7256645550132323" y="-0.6864346554356936" z="-0.04710007870830059"/>
        <rgb name="irradiance" value="0.03809687799557847, 0.053952759058410356, 0.07962763756250636"/>
    </emitter>
    <emitter type="directional" id="light-038">
        <vector name="direction" x="0.683670111276764" y="-0.1347123031290837" z="-0.717250147669887"/>
        <rgb name="irradiance" value="0.043674497724141406, 0.05321733504938305, 0.06350740847676553"/>
    </emitter>
    <emitter type="directional" id="light-039">
        <vector name="direction" x="-0.20243651141523084" y="-0.6615423341718772" z="-0.7220673091509237"/>
        <rgb name="irradiance" value="0.03650471233014402, 0.05225166342688464, 0.0780566217357659"/>
    </emitter>
    <emitter type="directional" id="light-040">
        <vector name="direction" x="-0.8928866955544251" y="0.27941213195230524" z="-0.35310368083576654"/>
        <rgb name="irradiance" value="0.06971453416013984, 0.048801203268136084, 0.012938652683314232"/>
    </emitter>
    <emitter type="directional" id="light-041">
        <vector name="direction" x="0.1237336958939042" y="-0.5067108970928067" z="-0.8531905058472214"/>
        <rgb name="irradiance" value="0.033045485948944374, 0.05226251584755529, 0.08477958220576026"/>
    </emitter>
    <emitter type="directional" id="light-042">
        <vector name="direction" x="0.8079857398183128" y="-0.5160197414382762" z="0.2843987881412795"/>
        <rgb name="irradiance" value="0.022774019684952965, 0.051490265978308566, 0.10941327054486179"/>
    </emitter>
    <emitter type="directional" id="light-043">
        <vector name="direction" x="-0.3643174656720818" y="-0.9049385839990046" z="-0.21990666974002407"/>
        <rgb name="irradiance" value="0.031757033709715894, 0.05054005968573756, 0.08703793932461805"/>
    </emitter>
    <emitter type="directional" id="light-044">
        <vector name="direction" x="0.9255443713059033" y="-0.0853857365078445" z="-0.36888601592493725"/>
        <rgb name="irradiance" value="0.04429008181728667, 0.04965315479937675, 0.05514689819037061"/>
    </emitter>
    <emitter type="directional" id="light-045">
        <vector name="direction" x="0.8313041186537641" y="-0.4864754163633033" z="-0.26884034589964173"/>
        <rgb name="irradiance" value="0.02209526738828519, 0.04842056814053354, 0.0997303856248237"/>
    </emitter>
    <emitter type="directional" id="light-046">
        <vector name="direction" x="0.42365166415586625" y="-0.6893003985397116" z="0.5876939918281963"/>
        <rgb name="irradiance" value="0.01936591407264898, 0.047746319341122334, 0.11220570510630973"/>
    </emitter>
    <emitter type="directional" id="light-047">
        <vector name="direction" x="0.5214959413782183" y="-0.5626074297951886" z="-0.6414942424256806"/>
        <rgb name="irradiance" value="0.022962240319425772, 0.04725119329466002, 0.0959368801214177"/>
    </emitter>
    <emitter type="directional" id="light-048">
        <vector name="direction" x="-0.5362471520703245" y="-0.7730054509485575" z="0.33897133315412314"/>
        <rgb name="irradiance" value="0.025190399013898884, 0.04688694068589807, 0.09220538753762662"/>
    </emitter>
    <emitter type="directional" id="light-049">
        <vector name="direction" x="-0.5310863627293225" y="0.3308937672550667" z="-0.7800362748710397"/>
        <rgb name="irradiance" value="0.05977016681803261, 0.043755416679773645, 0.010965372026458005"/>
    </emitter>
    <emitter type="directional" id="light-050">
        <vector name="direction" x="0.6488258129553393" y="0.1893149976442439" z="0.7370107842561076"/>
        <rgb name="irradiance" value="0.05900801550070426, 0.04278661648662836, 0.010668657769433305"/>
    </emitter>
    <emitter type="directional" id="light-051">
        <vector name="direction" x="-0.10552376551732866" y="-0.6773178470427579" z="0.7280832843764559"/>
        <rgb name="irradiance" value="0.019163324836852142, 0.04493328014747464, 0.10241842200624846"/>
    </emitter>
    <emitter type="directional" id="light-052">
        <vector name="direction" x="0.09670333061057877" y="-0.8857172152425519" z="-0.45404127617629664"/>
        <rgb name="irradiance" value="0.02295111976679614, 0.04300627545828549, 0.08680739318219016"/>
    </emitter>
    <emitter type="directional" id="light-053">
        <vector name="direction" x="0.006632355697731688" y="-0.9790330343082221" z="0.2035935401507976"/>
        <rgb name="irradiance" value="0.019953929181787608, 0.04029272807941103, 0.08687206227001415"/>
    </emitter>
    <emitter type="directional" id="light-054">
        <vector name="direction" x="0.5278251624047883" y="-0.8485768950335187" z="-0.03630221959648789"/>
        <rgb name="irradiance" value="0.016792711917647946, 0.039956868636367784, 0.09565638890909554"/>
    </emitter>
    <emitter type="directional" id="light-055">
        <vector name="direction" x="-0.002575507848062694" y="0.3086067089974674" z="-0.9511862414485804"/>
        <rgb name="irradiance" value="0.049036226146263615, 0.03828914864304477, 0.010620264034042594"/>
    </emitter>
    <emitter type="directional" id="light-056">
        <vector name="direction" x="-0.9415880691359118" y="0.3144708054409945" z="0.12049904807174781"/>
        <rgb name="irradiance" value="0.04579077366397126, 0.03613330011665612, 0.009683050813665788"/>
    </emitter>
    <emitter type="directional" id="light-057">
        <vector name="direction" x="0.055539819504587265" y="0.22093145903288158" z="0.9737066390135172"/>
        <rgb name="irradiance" value="0.04609404921253182, 0.03553266684757798, 0.012838160436555888"/>
    </emitter>
    <emitter type="directional" id="light-058">
        <vector name="direction" x="-0.3493998846394636" y="0.8699847108680102" z="-0.3479171215531573"/>
        <rgb name="irradiance" value="0.04235618627629992, 0.03560439855825162, 0.005154519714874506"/>
    </emitter>
    <emitter type="directional" id="light-059">
        <vector name="direction" x="0.505438362529363" y="0.6046544444354477" z="-0.6155688950134635"/>
        <rgb name="irradiance" value="0.03537781209483787, 0.034207834314202684, 0.006342768222515591"/>
    </emitter>
    <emitter type="directional" id="light-060">
        <vector name="direction" x="0.9091710273738991" y="0.39517457868721734" z="0.13132058232915717"/>
        <rgb name="irradiance" value="0.04224170158213583, 0.03144211361126094, 0.008757429095339818"/>
    </emitter>
    <emitter type="directional" id="light-061">
        <vector name="direction" x="-0.6324790965054048" y="0.041976595860136995" z="0.7734391752967402"/>
        <rgb name="irradiance" value="0.03658475084528698, 0.03054181166118136, 0.018981223758699983"/>
    </emitter>
    <emitter type="directional" id="light-062">
        <vector name="direction" x="-0.5449502924222652" y="0.6725032675084589" z="0.5007679442409768"/>
        <rgb name="irradiance" value="0.035304655301551635, 0.03166909087763067, 0.0036775562747181556"/>
    </emitter>
    <emitter type="directional" id="light-063">
        <vector name="direction" x="0.27177640570339856" y="0.9115357107897826" z="0.3086101638927464"/>
        <rgb name="irradiance" value="0.030549063750688697, 0.0304769815648733, 0.0054777044375776355"/>
    </emitter>
    <emitter type="envmap" id="residual">
        <string name="filename" value="sunrise.residual.exr"/>
        <transform name="to_world">
            <rotate y="1" angle="90"/>
        </transform>
    </emitter>
</scene>
