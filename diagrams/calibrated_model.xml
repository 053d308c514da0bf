<?xml version="1.0" encoding="UTF-8"?>
<parameters diagram="closed_loop_cascade" doc="fitted by blocksim fit">
    <param name="Ki" value="1.2779" unit="V/(m s)" doc="Table 1 read as eq. 19: Ki = Kp/T = 126.82/99.24"/>
    <param name="plant/Fc" value="3.3487042013008725" unit="N" doc="fitted in [0.5, 20] from 9.1, standard error 1.395641545495626, not identifiable"/>
    <param name="plant/Fs" value="5.817174779967734" unit="N" doc="fitted in [0.5, 30] from 22, standard error 34.77028935486907, not identifiable"/>
    <param name="plant/sigma0" value="718379.4746907812" unit="N/m" doc="fitted in [1000, 1e+06] from 1e+05, standard error 18337886.785025842, not identifiable"/>
    <param name="plant/sigma1" value="961.4602867072698" unit="N s/m" doc="fitted in [0, 3000] from 1680, standard error 16080.599412063251, not identifiable"/>
    <param name="plant/B" value="20.216044509227054" unit="N s/m" doc="fitted in [0, 60] from 1, standard error 12.977881294428316, not identifiable"/>
    <param name="plant/vs" value="0.050904428785873465" unit="m/s" doc="fitted in [0.001, 0.1] from 0.01, standard error 0.7786025522617146, not identifiable"/>
    <param name="plant/Cf" value="0.9154815744068014" unit="-" doc="fitted in [0.5, 1] from 0.86, standard error 0.3947878053993902, not identifiable"/>
    <param name="plant/V0A" value="5.8599525529300935e-06" unit="m^3" doc="fitted in [1e-06, 3e-05] from 5e-06, standard error 4.972633940559452e-05, not identifiable"/>
    <param name="plant/V0B" value="2.70462412497479e-05" unit="m^3" doc="fitted in [1e-06, 3e-05] from 5e-06, standard error 5.759782380525877e-05, not identifiable"/>
    <param name="plant/Mp" value="0.36990585077725846" unit="kg" doc="fitted in [0.1, 0.4] from 0.15, standard error 0.9176929955728371"/>
    <param name="plant/drod" value="0.006418022571502769" unit="m" doc="fitted in [0.004, 0.008] from 0.006, standard error 0.007054794914677266, not identifiable"/>
    <tuning objective="weighted least squares over 7 experiments, 26 residuals" value="983.9251484452783" start_value="13177.597571086746" evaluations="479" infeasible="24" algorithm="direct+bobyqa+levenberg-marquardt" stop="NO_CONVERGENCE: Maximum number of iterations reached. Number of iterations: 3."/>
</parameters>
