<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>ObsPy's obspy.io.xseed version 1.5.2</Source>
  <Module>ObsPy 1.5.2</Module>
  <ModuleURI>https://www.obspy.org</ModuleURI>
  <Created>2026-12-17T14:37:16.834244Z</Created>
  <Network code="BW">
    <Station code="FURT">
      <Latitude unit="DEGREES">0.0</Latitude>
      <Longitude unit="DEGREES">0.0</Longitude>
      <Elevation unit="METERS">123456.0</Elevation>
      <Site>
        <Name/>
      </Site>
      <CreationDate>2026-12-17T14:37:16.832916Z</CreationDate>
      <Channel code="EHZ" startDate="2001-01-01T00:00:00.000000Z" locationCode="">
        <Latitude unit="DEGREES">0.0</Latitude>
        <Longitude unit="DEGREES">0.0</Longitude>
        <Elevation unit="METERS">123456.0</Elevation>
        <Depth unit="METERS">123456.0</Depth>
        <SampleRate>200.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>671140000.0</Value>
            <Frequency>2.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>Digital Counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>1.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">3.0</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-4.444</Real>
                <Imaginary minusError="0.0" plusError="0.0">4.444</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-4.444</Real>
                <Imaginary minusError="0.0" plusError="0.0">-4.444</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-1.083</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>400.0</Value>
              <Frequency>2.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">2000.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1677850.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>-4.624365e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-8.258298e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0002260141</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0002539009</NumeratorCoefficient>
              <NumeratorCoefficient>7.665667e-07</NumeratorCoefficient>
              <NumeratorCoefficient>0.0003050186</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001712792</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0003494469</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0004491013</NumeratorCoefficient>
              <NumeratorCoefficient>0.0002631577</NumeratorCoefficient>
              <NumeratorCoefficient>0.0007897725</NumeratorCoefficient>
              <NumeratorCoefficient>3.857301e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.001091783</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0005999956</NumeratorCoefficient>
              <NumeratorCoefficient>0.001206435</NumeratorCoefficient>
              <NumeratorCoefficient>0.001397154</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0009624677</NumeratorCoefficient>
              <NumeratorCoefficient>-0.002313273</NumeratorCoefficient>
              <NumeratorCoefficient>0.0002078273</NumeratorCoefficient>
              <NumeratorCoefficient>0.003130074</NumeratorCoefficient>
              <NumeratorCoefficient>0.001137016</NumeratorCoefficient>
              <NumeratorCoefficient>-0.003543348</NumeratorCoefficient>
              <NumeratorCoefficient>-0.003024242</NumeratorCoefficient>
              <NumeratorCoefficient>0.003207636</NumeratorCoefficient>
              <NumeratorCoefficient>0.005238007</NumeratorCoefficient>
              <NumeratorCoefficient>-0.001803839</NumeratorCoefficient>
              <NumeratorCoefficient>-0.007375909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0008729728</NumeratorCoefficient>
              <NumeratorCoefficient>0.00887091</NumeratorCoefficient>
              <NumeratorCoefficient>0.004831847</NumeratorCoefficient>
              <NumeratorCoefficient>-0.009042305</NumeratorCoefficient>
              <NumeratorCoefficient>-0.009813905</NumeratorCoefficient>
              <NumeratorCoefficient>0.007179136</NumeratorCoefficient>
              <NumeratorCoefficient>0.015253</NumeratorCoefficient>
              <NumeratorCoefficient>-0.002628732</NumeratorCoefficient>
              <NumeratorCoefficient>-0.02026759</NumeratorCoefficient>
              <NumeratorCoefficient>-0.005142914</NumeratorCoefficient>
              <NumeratorCoefficient>0.02366362</NumeratorCoefficient>
              <NumeratorCoefficient>0.01657857</NumeratorCoefficient>
              <NumeratorCoefficient>-0.02387548</NumeratorCoefficient>
              <NumeratorCoefficient>-0.03227953</NumeratorCoefficient>
              <NumeratorCoefficient>0.01860678</NumeratorCoefficient>
              <NumeratorCoefficient>0.05394208</NumeratorCoefficient>
              <NumeratorCoefficient>-0.003140518</NumeratorCoefficient>
              <NumeratorCoefficient>-0.08849621</NumeratorCoefficient>
              <NumeratorCoefficient>-0.04014856</NumeratorCoefficient>
              <NumeratorCoefficient>0.1847636</NumeratorCoefficient>
              <NumeratorCoefficient>0.4066011</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">2000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <FIR>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>-8.7308e-08</NumeratorCoefficient>
              <NumeratorCoefficient>-3.51931e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-9.71925e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-2.14608e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.02308e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-6.55893e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-9.32316e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.12882e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-1.06662e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-4.8813e-06</NumeratorCoefficient>
              <NumeratorCoefficient>9.23576e-06</NumeratorCoefficient>
              <NumeratorCoefficient>3.49647e-05</NumeratorCoefficient>
              <NumeratorCoefficient>7.49246e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001301</NumeratorCoefficient>
              <NumeratorCoefficient>0.000198849</NumeratorCoefficient>
              <NumeratorCoefficient>0.000276163</NumeratorCoefficient>
              <NumeratorCoefficient>0.000353477</NumeratorCoefficient>
              <NumeratorCoefficient>0.000419285</NumeratorCoefficient>
              <NumeratorCoefficient>0.000460675</NumeratorCoefficient>
              <NumeratorCoefficient>0.000465695</NumeratorCoefficient>
              <NumeratorCoefficient>0.000426183</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034048</NumeratorCoefficient>
              <NumeratorCoefficient>0.000215308</NumeratorCoefficient>
              <NumeratorCoefficient>6.61223e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-8.4517e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00021059</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000287795</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000299266</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000121944</NumeratorCoefficient>
              <NumeratorCoefficient>3.13618e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018425</NumeratorCoefficient>
              <NumeratorCoefficient>0.000298726</NumeratorCoefficient>
              <NumeratorCoefficient>0.000343093</NumeratorCoefficient>
              <NumeratorCoefficient>0.000300629</NumeratorCoefficient>
              <NumeratorCoefficient>0.000175456</NumeratorCoefficient>
              <NumeratorCoefficient>-6.3234e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00020118</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000430542</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000391455</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240772</NumeratorCoefficient>
              <NumeratorCoefficient>-9.33714e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.000246552</NumeratorCoefficient>
              <NumeratorCoefficient>0.000458087</NumeratorCoefficient>
              <NumeratorCoefficient>0.000561824</NumeratorCoefficient>
              <NumeratorCoefficient>0.000518048</NumeratorCoefficient>
              <NumeratorCoefficient>0.000324455</NumeratorCoefficient>
              <NumeratorCoefficient>2.07424e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000318216</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000599959</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000738927</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000681586</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00042503</NumeratorCoefficient>
              <NumeratorCoefficient>-2.29937e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000423813</NumeratorCoefficient>
              <NumeratorCoefficient>0.000791898</NumeratorCoefficient>
              <NumeratorCoefficient>0.000968249</NumeratorCoefficient>
              <NumeratorCoefficient>0.000883947</NumeratorCoefficient>
              <NumeratorCoefficient>0.000538423</NumeratorCoefficient>
              <NumeratorCoefficient>6.33489e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000576688</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104741</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00125965</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0011283</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000659873</NumeratorCoefficient>
              <NumeratorCoefficient>4.08483e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000792039</NumeratorCoefficient>
              <NumeratorCoefficient>0.00138063</NumeratorCoefficient>
              <NumeratorCoefficient>0.00162149</NumeratorCoefficient>
              <NumeratorCoefficient>0.0014139</NumeratorCoefficient>
              <NumeratorCoefficient>0.000778594</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000137322</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00109203</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00181116</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00206512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0017401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000881521</NumeratorCoefficient>
              <NumeratorCoefficient>0.000305512</NumeratorCoefficient>
              <NumeratorCoefficient>0.00150241</NumeratorCoefficient>
              <NumeratorCoefficient>0.00236065</NumeratorCoefficient>
              <NumeratorCoefficient>0.00260134</NumeratorCoefficient>
              <NumeratorCoefficient>0.0021028</NumeratorCoefficient>
              <NumeratorCoefficient>0.000949518</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000575279</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00205605</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00305578</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00324243</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249505</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000956713</NumeratorCoefficient>
              <NumeratorCoefficient>0.000985808</NumeratorCoefficient>
              <NumeratorCoefficient>0.00279555</NumeratorCoefficient>
              <NumeratorCoefficient>0.00393079</NumeratorCoefficient>
              <NumeratorCoefficient>0.00400373</NumeratorCoefficient>
              <NumeratorCoefficient>0.002907</NumeratorCoefficient>
              <NumeratorCoefficient>0.00086809</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00159018</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037792</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00503334</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00490747</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00332582</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000634579</NumeratorCoefficient>
              <NumeratorCoefficient>0.0024651</NumeratorCoefficient>
              <NumeratorCoefficient>0.00509379</NumeratorCoefficient>
              <NumeratorCoefficient>0.00643738</NumeratorCoefficient>
              <NumeratorCoefficient>0.00599175</NumeratorCoefficient>
              <NumeratorCoefficient>0.00373693</NumeratorCoefficient>
              <NumeratorCoefficient>0.000183872</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00373032</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00688094</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00826953</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00732802</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00412354</NumeratorCoefficient>
              <NumeratorCoefficient>0.000604051</NumeratorCoefficient>
              <NumeratorCoefficient>0.00559764</NumeratorCoefficient>
              <NumeratorCoefficient>0.00940314</NumeratorCoefficient>
              <NumeratorCoefficient>0.0107765</NumeratorCoefficient>
              <NumeratorCoefficient>0.00906772</NumeratorCoefficient>
              <NumeratorCoefficient>0.00446908</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00195677</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00849721</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0132197</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0145092</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115716</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00475745</NumeratorCoefficient>
              <NumeratorCoefficient>0.00440338</NumeratorCoefficient>
              <NumeratorCoefficient>0.0134948</NumeratorCoefficient>
              <NumeratorCoefficient>0.0197903</NumeratorCoefficient>
              <NumeratorCoefficient>0.0209845</NumeratorCoefficient>
              <NumeratorCoefficient>0.0158991</NumeratorCoefficient>
              <NumeratorCoefficient>0.00497459</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00960302</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0242101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0344905</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0363181</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0268043</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00510957</NumeratorCoefficient>
              <NumeratorCoefficient>0.0271481</NumeratorCoefficient>
              <NumeratorCoefficient>0.0660075</NumeratorCoefficient>
              <NumeratorCoefficient>0.105808</NumeratorCoefficient>
              <NumeratorCoefficient>0.140236</NumeratorCoefficient>
              <NumeratorCoefficient>0.163569</NumeratorCoefficient>
              <NumeratorCoefficient>0.171822</NumeratorCoefficient>
              <NumeratorCoefficient>0.163569</NumeratorCoefficient>
              <NumeratorCoefficient>0.140236</NumeratorCoefficient>
              <NumeratorCoefficient>0.105808</NumeratorCoefficient>
              <NumeratorCoefficient>0.0660075</NumeratorCoefficient>
              <NumeratorCoefficient>0.0271481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00510957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0268043</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0363181</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0344905</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0242101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00960302</NumeratorCoefficient>
              <NumeratorCoefficient>0.00497459</NumeratorCoefficient>
              <NumeratorCoefficient>0.0158991</NumeratorCoefficient>
              <NumeratorCoefficient>0.0209845</NumeratorCoefficient>
              <NumeratorCoefficient>0.0197903</NumeratorCoefficient>
              <NumeratorCoefficient>0.0134948</NumeratorCoefficient>
              <NumeratorCoefficient>0.00440338</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00475745</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115716</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0145092</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0132197</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00849721</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00195677</NumeratorCoefficient>
              <NumeratorCoefficient>0.00446908</NumeratorCoefficient>
              <NumeratorCoefficient>0.00906772</NumeratorCoefficient>
              <NumeratorCoefficient>0.0107765</NumeratorCoefficient>
              <NumeratorCoefficient>0.00940314</NumeratorCoefficient>
              <NumeratorCoefficient>0.00559764</NumeratorCoefficient>
              <NumeratorCoefficient>0.000604051</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00412354</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00732802</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00826953</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00688094</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00373032</NumeratorCoefficient>
              <NumeratorCoefficient>0.000183872</NumeratorCoefficient>
              <NumeratorCoefficient>0.00373693</NumeratorCoefficient>
              <NumeratorCoefficient>0.00599175</NumeratorCoefficient>
              <NumeratorCoefficient>0.00643738</NumeratorCoefficient>
              <NumeratorCoefficient>0.00509379</NumeratorCoefficient>
              <NumeratorCoefficient>0.0024651</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000634579</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00332582</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00490747</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00503334</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037792</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00159018</NumeratorCoefficient>
              <NumeratorCoefficient>0.00086809</NumeratorCoefficient>
              <NumeratorCoefficient>0.002907</NumeratorCoefficient>
              <NumeratorCoefficient>0.00400373</NumeratorCoefficient>
              <NumeratorCoefficient>0.00393079</NumeratorCoefficient>
              <NumeratorCoefficient>0.00279555</NumeratorCoefficient>
              <NumeratorCoefficient>0.000985808</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000956713</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249505</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00324243</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00305578</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00205605</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000575279</NumeratorCoefficient>
              <NumeratorCoefficient>0.000949518</NumeratorCoefficient>
              <NumeratorCoefficient>0.0021028</NumeratorCoefficient>
              <NumeratorCoefficient>0.00260134</NumeratorCoefficient>
              <NumeratorCoefficient>0.00236065</NumeratorCoefficient>
              <NumeratorCoefficient>0.00150241</NumeratorCoefficient>
              <NumeratorCoefficient>0.000305512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000881521</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0017401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00206512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00181116</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00109203</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000137322</NumeratorCoefficient>
              <NumeratorCoefficient>0.000778594</NumeratorCoefficient>
              <NumeratorCoefficient>0.0014139</NumeratorCoefficient>
              <NumeratorCoefficient>0.00162149</NumeratorCoefficient>
              <NumeratorCoefficient>0.00138063</NumeratorCoefficient>
              <NumeratorCoefficient>0.000792039</NumeratorCoefficient>
              <NumeratorCoefficient>4.08483e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000659873</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0011283</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00125965</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104741</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000576688</NumeratorCoefficient>
              <NumeratorCoefficient>6.33489e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.000538423</NumeratorCoefficient>
              <NumeratorCoefficient>0.000883947</NumeratorCoefficient>
              <NumeratorCoefficient>0.000968249</NumeratorCoefficient>
              <NumeratorCoefficient>0.000791898</NumeratorCoefficient>
              <NumeratorCoefficient>0.000423813</NumeratorCoefficient>
              <NumeratorCoefficient>-2.29937e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00042503</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000681586</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000738927</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000599959</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000318216</NumeratorCoefficient>
              <NumeratorCoefficient>2.07424e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000324455</NumeratorCoefficient>
              <NumeratorCoefficient>0.000518048</NumeratorCoefficient>
              <NumeratorCoefficient>0.000561824</NumeratorCoefficient>
              <NumeratorCoefficient>0.000458087</NumeratorCoefficient>
              <NumeratorCoefficient>0.000246552</NumeratorCoefficient>
              <NumeratorCoefficient>-9.33714e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240772</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000391455</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000430542</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00020118</NumeratorCoefficient>
              <NumeratorCoefficient>-6.3234e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.000175456</NumeratorCoefficient>
              <NumeratorCoefficient>0.000300629</NumeratorCoefficient>
              <NumeratorCoefficient>0.000343093</NumeratorCoefficient>
              <NumeratorCoefficient>0.000298726</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018425</NumeratorCoefficient>
              <NumeratorCoefficient>3.13618e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000121944</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000299266</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000287795</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00021059</NumeratorCoefficient>
              <NumeratorCoefficient>-8.4517e-05</NumeratorCoefficient>
              <NumeratorCoefficient>6.61223e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000215308</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034048</NumeratorCoefficient>
              <NumeratorCoefficient>0.000426183</NumeratorCoefficient>
              <NumeratorCoefficient>0.000465695</NumeratorCoefficient>
              <NumeratorCoefficient>0.000460675</NumeratorCoefficient>
              <NumeratorCoefficient>0.000419285</NumeratorCoefficient>
              <NumeratorCoefficient>0.000353477</NumeratorCoefficient>
              <NumeratorCoefficient>0.000276163</NumeratorCoefficient>
              <NumeratorCoefficient>0.000198849</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001301</NumeratorCoefficient>
              <NumeratorCoefficient>7.49246e-05</NumeratorCoefficient>
              <NumeratorCoefficient>3.49647e-05</NumeratorCoefficient>
              <NumeratorCoefficient>9.23576e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.8813e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.06662e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-1.12882e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-9.32316e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-6.55893e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.02308e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-2.14608e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-9.71925e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-3.51931e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-8.7308e-08</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">1000.0</InputSampleRate>
              <Factor>5</Factor>
              <Offset>0</Offset>
              <Delay>0.149</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
