<?xml version="1.0"?>
<!-- A Smith predictor (O. J. M. Smith, "Closer control of loops with dead time",
     Chem. Eng. Progress 53 (1957) 217-219) around the dead-time plant
     K e^(-theta s) / (tau s + 1). The controller sees the plant's output plus the
     model's undelayed output minus its delayed one; with a perfect model that is
     the undelayed output, so the PI tuned as in pi_loop.xml (Kp/Ki = tau cancels
     the pole) gives the loop without dead time, delayed: after the step at 0.5 s,
     x = 1 - exp(-wc (t - 0.5 - theta)) for t >= 0.5 + theta, 0 before. -->
<diagram name="smith_predictor" version="1">
  <parameters>
    <param name="K" value="2" unit="-" doc="plant gain"/>
    <param name="tau" value="0.5" unit="s" doc="plant time constant"/>
    <param name="theta" value="0.4" unit="s" doc="plant dead time (transport delay)"/>
    <param name="wc" value="4" unit="rad/s" doc="closed-loop bandwidth of the undelayed loop"/>
    <param name="Ki" value="wc/K" unit="1/s"/>
    <param name="Kp" value="tau*Ki" unit="-"/>
  </parameters>

  <block type="Step" name="ref" time="0.5" final="1"/>
  <block type="PID" name="pi" Kp="Kp" Ki="Ki" Kd="0"/>
  <!-- the plant: a lag, then its dead time -->
  <block type="TransferFunction" name="lag" num="K" den="tau, 1"/>
  <block type="TransportDelay" name="dead_time" delay="theta" y0="0"/>
  <!-- the predictor: the same model, undelayed and delayed -->
  <block type="TransferFunction" name="model" num="K" den="tau, 1"/>
  <block type="TransportDelay" name="model_delay" delay="theta" y0="0"/>
  <!-- e = ref - (x + model - model delayed) -->
  <block type="Sum" name="err" signs="+--+"/>

  <connect from="ref" to="err.in1"/>
  <connect from="dead_time" to="err.in2"/>
  <connect from="model" to="err.in3"/>
  <connect from="model_delay" to="err.in4"/>
  <connect from="err" to="pi.e"/>
  <connect from="pi.u" to="lag.u"/>
  <connect from="lag" to="dead_time.u"/>
  <connect from="pi.u" to="model.u"/>
  <connect from="model" to="model_delay.u"/>

  <log signal="ref" as="x_ref"/>
  <log signal="dead_time" as="x"/>
  <log signal="pi.u" as="u"/>

  <simulation t_end="3" rtol="1e-8" output_interval="1e-2"/>
</diagram>
