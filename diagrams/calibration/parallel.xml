<?xml version="1.0" encoding="UTF-8"?>
<parameters diagram="closed_loop_cascade" doc="fitted by blocksim fit">
    <param name="plant/Fc" value="3.7500000000000004" unit="N" doc="fitted in [0.5, 20] from 9.1, standard error 6.247688930487062, not identifiable"/>
    <param name="plant/Fs" value="5.416666666666667" unit="N" doc="fitted in [0.5, 30] from 22, standard error 12.913264856773997, not identifiable"/>
    <param name="plant/sigma0" value="833499.9999999999" unit="N/m" doc="fitted in [1000, 1e+06] from 1e+05, standard error 6976676.36364582, not identifiable"/>
    <param name="plant/sigma1" value="611.1111111111112" unit="N s/m" doc="fitted in [0, 3000] from 1680, standard error 4657.1231433737385, not identifiable"/>
    <param name="plant/B" value="23.333333333333332" unit="N s/m" doc="fitted in [0, 60] from 1, standard error 3.351576327255336"/>
    <param name="plant/vs" value="0.08349999999999999" unit="m/s" doc="fitted in [0.001, 0.1] from 0.01, standard error 0.55557895600371, not identifiable"/>
    <param name="plant/Cf" value="0.9166666666666666" unit="-" doc="fitted in [0.5, 1] from 0.86, standard error 1.0863223004340647"/>
    <param name="plant/V0A" value="1.55e-05" unit="m^3" doc="fitted in [1e-06, 3e-05] from 5e-06, standard error 8.566537555099727e-05, not identifiable"/>
    <param name="plant/V0B" value="1.8722222222222223e-05" unit="m^3" doc="fitted in [1e-06, 3e-05] from 5e-06, standard error 6.679184013518549e-05, not identifiable"/>
    <param name="plant/Mp" value="0.31666666666666665" unit="kg" doc="fitted in [0.1, 0.4] from 0.15, standard error 1.4642019467950353, not identifiable"/>
    <param name="plant/drod" value="0.006" unit="m" doc="fitted in [0.004, 0.008] from 0.006, standard error 0.014994352886816885, not identifiable"/>
    <tuning objective="weighted least squares over 7 experiments, 26 residuals" value="1411.3777314358638" start_value="21565.85964797467" evaluations="441" infeasible="22" algorithm="direct+bobyqa+levenberg-marquardt" stop="NO_CONVERGENCE: Maximum number of iterations reached. Number of iterations: 3."/>
</parameters>
