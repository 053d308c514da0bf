<?xml version="1.0" encoding="UTF-8"?>
<parameters diagram="closed_loop_cascade" doc="fitted by blocksim fit">
    <param name="plant/Fc" value="3.7500000000000004" unit="N" doc="fitted in [0.5, 20] from 9.1, standard error 3.2768275320579794, not identifiable"/>
    <param name="plant/Fs" value="5.416666666666667" unit="N" doc="fitted in [0.5, 30] from 22, standard error 59.855314328833245, not identifiable"/>
    <param name="plant/sigma0" value="722499.9999999999" unit="N/m" doc="fitted in [1000, 1e+06] from 1e+05, standard error 15549387.209826475, not identifiable"/>
    <param name="plant/sigma1" value="944.4444444444445" unit="N s/m" doc="fitted in [0, 3000] from 1680, standard error 20992.88913819474, not identifiable"/>
    <param name="plant/B" value="23.333333333333332" unit="N s/m" doc="fitted in [0, 60] from 1, standard error 16.241018764143465, not identifiable"/>
    <param name="plant/vs" value="0.0505" unit="m/s" doc="fitted in [0.001, 0.1] from 0.01, standard error 1.0141717108064616, not identifiable"/>
    <param name="plant/Cf" value="0.9166666666666666" unit="-" doc="fitted in [0.5, 1] from 0.86, standard error 0.9026511430668764, not identifiable"/>
    <param name="plant/V0A" value="5.833333333333334e-06" unit="m^3" doc="fitted in [1e-06, 3e-05] from 5e-06, standard error 3.190001268908036e-05, not identifiable"/>
    <param name="plant/V0B" value="2.7314814814814816e-05" unit="m^3" doc="fitted in [1e-06, 3e-05] from 5e-06, standard error 6.494008771143389e-05, not identifiable"/>
    <param name="plant/Mp" value="0.3944444444444445" unit="kg" doc="fitted in [0.1, 0.4] from 0.15, standard error 1.9916395200422272, not identifiable"/>
    <param name="plant/drod" value="0.006444444444444445" unit="m" doc="fitted in [0.004, 0.008] from 0.006, standard error 0.008364081972784976, not identifiable"/>
    <tuning objective="weighted least squares over 7 experiments, 26 residuals" value="1197.9802632271844" start_value="13177.597571086746" evaluations="383" infeasible="21" algorithm="direct+levenberg-marquardt" stop="CONVERGENCE: Parameter tolerance reached. Relative step_norm: 1.407663e-10 &lt;= 1.000000e-08."/>
</parameters>
