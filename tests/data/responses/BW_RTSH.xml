<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>Jane</Source>
  <Sender>Jane</Sender>
  <Module>JANE WEB SERVICE: fdsnws-station | Jane version: 0.0.0+archive</Module>
  <ModuleURI>http://jane/fdsnws/station/1/query?station=RTSH&amp;level=response&amp;starttime=2009-07-19&amp;endtime=2009-07-21</ModuleURI>
  <Created>2016-11-23T12:04:00.000000Z</Created>
  <Network code="BW" startDate="1999-01-01T00:00:00.000000Z">
    <Description>BayernNetz</Description>
    <TotalNumberStations>80</TotalNumberStations>
    <SelectedNumberStations>1</SelectedNumberStations>
    <Station code="RTSH" startDate="2004-01-01T00:00:00.000000Z">
      <Latitude unit="DEGREES" minusError="0.0" plusError="0.0">47.754452</Latitude>
      <Longitude unit="DEGREES" minusError="0.0" plusError="0.0">12.849878</Longitude>
      <Elevation minusError="0.0" plusError="0.0">1638.0</Elevation>
      <Site>
        <Name>Staufenhaus, Bavaria, BW-Net</Name>
      </Site>
      <CreationDate>2010-05-12T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>9</TotalNumberChannels>
      <SelectedNumberChannels>3</SelectedNumberChannels>
      <Channel code="EHZ" startDate="2007-07-18T00:00:00.000000Z" endDate="2010-05-12T00:00:00.000000Z" locationCode="">
        <Latitude unit="DEGREES" minusError="0.0" plusError="0.0">47.754452</Latitude>
        <Longitude unit="DEGREES" minusError="0.0" plusError="0.0">12.849878</Longitude>
        <Elevation minusError="0.0" plusError="0.0">1638.0</Elevation>
        <Depth minusError="0.0" plusError="0.0">0.0</Depth>
        <Azimuth unit="DEGREES" minusError="0.0" plusError="0.0">0.0</Azimuth>
        <Dip unit="DEGREES" minusError="0.0" plusError="0.0">-90.0</Dip>
        <Type>TRIGGERED</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S" minusError="0.0" plusError="0.0">200.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE" minusError="0.0" plusError="0.0">0.02</ClockDrift>
        <CalibrationUnits>
          <Name>A</Name>
          <Description>Amperes</Description>
        </CalibrationUnits>
        <Sensor>
          <Type>Lennartz LE-3D/1 seismometer</Type>
        </Sensor>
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
              <NormalizationFrequency unit="HERTZ" minusError="0.0" plusError="0.0">3.0</NormalizationFrequency>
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
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">2000.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.0</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1677850.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR name="SCPXDECI2X1">
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>-4.6243649e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-8.2582977e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0002260141</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00025390089</NumeratorCoefficient>
              <NumeratorCoefficient>7.665667e-07</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030501859</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001712792</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0003494469</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0004491013</NumeratorCoefficient>
              <NumeratorCoefficient>0.00026315771</NumeratorCoefficient>
              <NumeratorCoefficient>0.00078977249</NumeratorCoefficient>
              <NumeratorCoefficient>3.8573009e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0010917831</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0005999956</NumeratorCoefficient>
              <NumeratorCoefficient>0.001206435</NumeratorCoefficient>
              <NumeratorCoefficient>0.0013971539</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00096246769</NumeratorCoefficient>
              <NumeratorCoefficient>-0.002313273</NumeratorCoefficient>
              <NumeratorCoefficient>0.0002078273</NumeratorCoefficient>
              <NumeratorCoefficient>0.0031300739</NumeratorCoefficient>
              <NumeratorCoefficient>0.001137016</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0035433481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0030242419</NumeratorCoefficient>
              <NumeratorCoefficient>0.0032076361</NumeratorCoefficient>
              <NumeratorCoefficient>0.0052380068</NumeratorCoefficient>
              <NumeratorCoefficient>-0.001803839</NumeratorCoefficient>
              <NumeratorCoefficient>-0.007375909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00087297283</NumeratorCoefficient>
              <NumeratorCoefficient>0.0088709099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0048318468</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0090423049</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0098139048</NumeratorCoefficient>
              <NumeratorCoefficient>0.0071791359</NumeratorCoefficient>
              <NumeratorCoefficient>0.015253</NumeratorCoefficient>
              <NumeratorCoefficient>-0.002628732</NumeratorCoefficient>
              <NumeratorCoefficient>-0.020267591</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0051429141</NumeratorCoefficient>
              <NumeratorCoefficient>0.02366362</NumeratorCoefficient>
              <NumeratorCoefficient>0.01657857</NumeratorCoefficient>
              <NumeratorCoefficient>-0.023875481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.032279529</NumeratorCoefficient>
              <NumeratorCoefficient>0.01860678</NumeratorCoefficient>
              <NumeratorCoefficient>0.053942081</NumeratorCoefficient>
              <NumeratorCoefficient>-0.003140518</NumeratorCoefficient>
              <NumeratorCoefficient>-0.088496208</NumeratorCoefficient>
              <NumeratorCoefficient>-0.04014856</NumeratorCoefficient>
              <NumeratorCoefficient>0.1847636</NumeratorCoefficient>
              <NumeratorCoefficient>0.4066011</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">2000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.0</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <FIR name="LE24XDECI5">
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>-8.7308003e-08</NumeratorCoefficient>
              <NumeratorCoefficient>-3.5193099e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-9.7192503e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-2.1460801e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.0230798e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-6.5589302e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-9.3231602e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.12882e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-1.06662e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-4.8812999e-06</NumeratorCoefficient>
              <NumeratorCoefficient>9.2357604e-06</NumeratorCoefficient>
              <NumeratorCoefficient>3.4964702e-05</NumeratorCoefficient>
              <NumeratorCoefficient>7.4924603e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001301</NumeratorCoefficient>
              <NumeratorCoefficient>0.000198849</NumeratorCoefficient>
              <NumeratorCoefficient>0.00027616299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00035347699</NumeratorCoefficient>
              <NumeratorCoefficient>0.000419285</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046067499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046569499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042618299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034048001</NumeratorCoefficient>
              <NumeratorCoefficient>0.000215308</NumeratorCoefficient>
              <NumeratorCoefficient>6.6122302e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-8.4517e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00021059001</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000287795</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00029926599</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000121944</NumeratorCoefficient>
              <NumeratorCoefficient>3.13618e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018425001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00029872599</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034309301</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030062901</NumeratorCoefficient>
              <NumeratorCoefficient>0.00017545601</NumeratorCoefficient>
              <NumeratorCoefficient>-6.3234002e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00020118</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00043054199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00039145499</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240772</NumeratorCoefficient>
              <NumeratorCoefficient>-9.33714e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00024655199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00045808699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00056182401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00051804801</NumeratorCoefficient>
              <NumeratorCoefficient>0.000324455</NumeratorCoefficient>
              <NumeratorCoefficient>2.07424e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00031821601</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00059995899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00073892699</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00068158598</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00042503001</NumeratorCoefficient>
              <NumeratorCoefficient>-2.29937e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042381301</NumeratorCoefficient>
              <NumeratorCoefficient>0.000791898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00096824899</NumeratorCoefficient>
              <NumeratorCoefficient>0.00088394701</NumeratorCoefficient>
              <NumeratorCoefficient>0.00053842302</NumeratorCoefficient>
              <NumeratorCoefficient>6.3348898e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00057668798</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104741</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00125965</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0011283</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00065987301</NumeratorCoefficient>
              <NumeratorCoefficient>4.0848299e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00079203898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00138063</NumeratorCoefficient>
              <NumeratorCoefficient>0.00162149</NumeratorCoefficient>
              <NumeratorCoefficient>0.0014139001</NumeratorCoefficient>
              <NumeratorCoefficient>0.000778594</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000137322</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00109203</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00181116</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00206512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0017401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00088152097</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030551199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00150241</NumeratorCoefficient>
              <NumeratorCoefficient>0.0023606501</NumeratorCoefficient>
              <NumeratorCoefficient>0.0026013399</NumeratorCoefficient>
              <NumeratorCoefficient>0.0021027999</NumeratorCoefficient>
              <NumeratorCoefficient>0.000949518</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000575279</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0020560501</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00305578</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00324243</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249505</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00095671299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00098580797</NumeratorCoefficient>
              <NumeratorCoefficient>0.00279555</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039307899</NumeratorCoefficient>
              <NumeratorCoefficient>0.0040037301</NumeratorCoefficient>
              <NumeratorCoefficient>0.002907</NumeratorCoefficient>
              <NumeratorCoefficient>0.00086809002</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00159018</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037791999</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0050333398</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0049074702</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00332582</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00063457899</NumeratorCoefficient>
              <NumeratorCoefficient>0.0024651</NumeratorCoefficient>
              <NumeratorCoefficient>0.0050937901</NumeratorCoefficient>
              <NumeratorCoefficient>0.0064373799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0059917499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00373693</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018387201</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037303199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0068809399</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082695298</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0073280199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0041235401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00060405099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0055976398</NumeratorCoefficient>
              <NumeratorCoefficient>0.0094031403</NumeratorCoefficient>
              <NumeratorCoefficient>0.0107765</NumeratorCoefficient>
              <NumeratorCoefficient>0.0090677198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044690799</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00195677</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0084972102</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0132197</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0145092</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115716</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00475745</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044033802</NumeratorCoefficient>
              <NumeratorCoefficient>0.0134948</NumeratorCoefficient>
              <NumeratorCoefficient>0.019790299</NumeratorCoefficient>
              <NumeratorCoefficient>0.020984501</NumeratorCoefficient>
              <NumeratorCoefficient>0.015899099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0049745901</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0096030198</NumeratorCoefficient>
              <NumeratorCoefficient>-0.024210099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0344905</NumeratorCoefficient>
              <NumeratorCoefficient>-0.036318101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0268043</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00510957</NumeratorCoefficient>
              <NumeratorCoefficient>0.0271481</NumeratorCoefficient>
              <NumeratorCoefficient>0.066007502</NumeratorCoefficient>
              <NumeratorCoefficient>0.105808</NumeratorCoefficient>
              <NumeratorCoefficient>0.14023601</NumeratorCoefficient>
              <NumeratorCoefficient>0.163569</NumeratorCoefficient>
              <NumeratorCoefficient>0.171822</NumeratorCoefficient>
              <NumeratorCoefficient>0.163569</NumeratorCoefficient>
              <NumeratorCoefficient>0.14023601</NumeratorCoefficient>
              <NumeratorCoefficient>0.105808</NumeratorCoefficient>
              <NumeratorCoefficient>0.066007502</NumeratorCoefficient>
              <NumeratorCoefficient>0.0271481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00510957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0268043</NumeratorCoefficient>
              <NumeratorCoefficient>-0.036318101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0344905</NumeratorCoefficient>
              <NumeratorCoefficient>-0.024210099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0096030198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0049745901</NumeratorCoefficient>
              <NumeratorCoefficient>0.015899099</NumeratorCoefficient>
              <NumeratorCoefficient>0.020984501</NumeratorCoefficient>
              <NumeratorCoefficient>0.019790299</NumeratorCoefficient>
              <NumeratorCoefficient>0.0134948</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044033802</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00475745</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115716</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0145092</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0132197</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0084972102</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00195677</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044690799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0090677198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0107765</NumeratorCoefficient>
              <NumeratorCoefficient>0.0094031403</NumeratorCoefficient>
              <NumeratorCoefficient>0.0055976398</NumeratorCoefficient>
              <NumeratorCoefficient>0.00060405099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0041235401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0073280199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082695298</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0068809399</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037303199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018387201</NumeratorCoefficient>
              <NumeratorCoefficient>0.00373693</NumeratorCoefficient>
              <NumeratorCoefficient>0.0059917499</NumeratorCoefficient>
              <NumeratorCoefficient>0.0064373799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0050937901</NumeratorCoefficient>
              <NumeratorCoefficient>0.0024651</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00063457899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00332582</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0049074702</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0050333398</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037791999</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00159018</NumeratorCoefficient>
              <NumeratorCoefficient>0.00086809002</NumeratorCoefficient>
              <NumeratorCoefficient>0.002907</NumeratorCoefficient>
              <NumeratorCoefficient>0.0040037301</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039307899</NumeratorCoefficient>
              <NumeratorCoefficient>0.00279555</NumeratorCoefficient>
              <NumeratorCoefficient>0.00098580797</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00095671299</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249505</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00324243</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00305578</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0020560501</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000575279</NumeratorCoefficient>
              <NumeratorCoefficient>0.000949518</NumeratorCoefficient>
              <NumeratorCoefficient>0.0021027999</NumeratorCoefficient>
              <NumeratorCoefficient>0.0026013399</NumeratorCoefficient>
              <NumeratorCoefficient>0.0023606501</NumeratorCoefficient>
              <NumeratorCoefficient>0.00150241</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030551199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00088152097</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0017401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00206512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00181116</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00109203</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000137322</NumeratorCoefficient>
              <NumeratorCoefficient>0.000778594</NumeratorCoefficient>
              <NumeratorCoefficient>0.0014139001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00162149</NumeratorCoefficient>
              <NumeratorCoefficient>0.00138063</NumeratorCoefficient>
              <NumeratorCoefficient>0.00079203898</NumeratorCoefficient>
              <NumeratorCoefficient>4.0848299e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00065987301</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0011283</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00125965</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104741</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00057668798</NumeratorCoefficient>
              <NumeratorCoefficient>6.3348898e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00053842302</NumeratorCoefficient>
              <NumeratorCoefficient>0.00088394701</NumeratorCoefficient>
              <NumeratorCoefficient>0.00096824899</NumeratorCoefficient>
              <NumeratorCoefficient>0.000791898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042381301</NumeratorCoefficient>
              <NumeratorCoefficient>-2.29937e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00042503001</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00068158598</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00073892699</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00059995899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00031821601</NumeratorCoefficient>
              <NumeratorCoefficient>2.07424e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000324455</NumeratorCoefficient>
              <NumeratorCoefficient>0.00051804801</NumeratorCoefficient>
              <NumeratorCoefficient>0.00056182401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00045808699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00024655199</NumeratorCoefficient>
              <NumeratorCoefficient>-9.33714e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240772</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00039145499</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00043054199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00020118</NumeratorCoefficient>
              <NumeratorCoefficient>-6.3234002e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00017545601</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030062901</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034309301</NumeratorCoefficient>
              <NumeratorCoefficient>0.00029872599</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018425001</NumeratorCoefficient>
              <NumeratorCoefficient>3.13618e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000121944</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00029926599</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000287795</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00021059001</NumeratorCoefficient>
              <NumeratorCoefficient>-8.4517e-05</NumeratorCoefficient>
              <NumeratorCoefficient>6.6122302e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000215308</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034048001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042618299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046569499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046067499</NumeratorCoefficient>
              <NumeratorCoefficient>0.000419285</NumeratorCoefficient>
              <NumeratorCoefficient>0.00035347699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00027616299</NumeratorCoefficient>
              <NumeratorCoefficient>0.000198849</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001301</NumeratorCoefficient>
              <NumeratorCoefficient>7.4924603e-05</NumeratorCoefficient>
              <NumeratorCoefficient>3.4964702e-05</NumeratorCoefficient>
              <NumeratorCoefficient>9.2357604e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.8812999e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.06662e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-1.12882e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-9.3231602e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-6.5589302e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.0230798e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-2.1460801e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-9.7192503e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-3.5193099e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-8.7308003e-08</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">1000.0</InputSampleRate>
              <Factor>5</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.149</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="EHN" startDate="2007-07-18T00:00:00.000000Z" endDate="2010-05-12T00:00:00.000000Z" locationCode="">
        <Latitude unit="DEGREES" minusError="0.0" plusError="0.0">47.754452</Latitude>
        <Longitude unit="DEGREES" minusError="0.0" plusError="0.0">12.849878</Longitude>
        <Elevation minusError="0.0" plusError="0.0">1638.0</Elevation>
        <Depth minusError="0.0" plusError="0.0">0.0</Depth>
        <Azimuth unit="DEGREES" minusError="0.0" plusError="0.0">0.0</Azimuth>
        <Dip unit="DEGREES" minusError="0.0" plusError="0.0">0.0</Dip>
        <Type>TRIGGERED</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S" minusError="0.0" plusError="0.0">200.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE" minusError="0.0" plusError="0.0">0.02</ClockDrift>
        <CalibrationUnits>
          <Name>A</Name>
          <Description>Amperes</Description>
        </CalibrationUnits>
        <Sensor>
          <Type>Lennartz LE-3D/1 seismometer</Type>
        </Sensor>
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
              <NormalizationFrequency unit="HERTZ" minusError="0.0" plusError="0.0">3.0</NormalizationFrequency>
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
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">2000.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.0</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1677850.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR name="SCPXDECI2X1">
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>-4.6243649e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-8.2582977e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0002260141</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00025390089</NumeratorCoefficient>
              <NumeratorCoefficient>7.665667e-07</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030501859</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001712792</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0003494469</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0004491013</NumeratorCoefficient>
              <NumeratorCoefficient>0.00026315771</NumeratorCoefficient>
              <NumeratorCoefficient>0.00078977249</NumeratorCoefficient>
              <NumeratorCoefficient>3.8573009e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0010917831</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0005999956</NumeratorCoefficient>
              <NumeratorCoefficient>0.001206435</NumeratorCoefficient>
              <NumeratorCoefficient>0.0013971539</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00096246769</NumeratorCoefficient>
              <NumeratorCoefficient>-0.002313273</NumeratorCoefficient>
              <NumeratorCoefficient>0.0002078273</NumeratorCoefficient>
              <NumeratorCoefficient>0.0031300739</NumeratorCoefficient>
              <NumeratorCoefficient>0.001137016</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0035433481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0030242419</NumeratorCoefficient>
              <NumeratorCoefficient>0.0032076361</NumeratorCoefficient>
              <NumeratorCoefficient>0.0052380068</NumeratorCoefficient>
              <NumeratorCoefficient>-0.001803839</NumeratorCoefficient>
              <NumeratorCoefficient>-0.007375909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00087297283</NumeratorCoefficient>
              <NumeratorCoefficient>0.0088709099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0048318468</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0090423049</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0098139048</NumeratorCoefficient>
              <NumeratorCoefficient>0.0071791359</NumeratorCoefficient>
              <NumeratorCoefficient>0.015253</NumeratorCoefficient>
              <NumeratorCoefficient>-0.002628732</NumeratorCoefficient>
              <NumeratorCoefficient>-0.020267591</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0051429141</NumeratorCoefficient>
              <NumeratorCoefficient>0.02366362</NumeratorCoefficient>
              <NumeratorCoefficient>0.01657857</NumeratorCoefficient>
              <NumeratorCoefficient>-0.023875481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.032279529</NumeratorCoefficient>
              <NumeratorCoefficient>0.01860678</NumeratorCoefficient>
              <NumeratorCoefficient>0.053942081</NumeratorCoefficient>
              <NumeratorCoefficient>-0.003140518</NumeratorCoefficient>
              <NumeratorCoefficient>-0.088496208</NumeratorCoefficient>
              <NumeratorCoefficient>-0.04014856</NumeratorCoefficient>
              <NumeratorCoefficient>0.1847636</NumeratorCoefficient>
              <NumeratorCoefficient>0.4066011</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">2000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.0</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <FIR name="LE24XDECI5">
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>-8.7308003e-08</NumeratorCoefficient>
              <NumeratorCoefficient>-3.5193099e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-9.7192503e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-2.1460801e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.0230798e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-6.5589302e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-9.3231602e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.12882e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-1.06662e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-4.8812999e-06</NumeratorCoefficient>
              <NumeratorCoefficient>9.2357604e-06</NumeratorCoefficient>
              <NumeratorCoefficient>3.4964702e-05</NumeratorCoefficient>
              <NumeratorCoefficient>7.4924603e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001301</NumeratorCoefficient>
              <NumeratorCoefficient>0.000198849</NumeratorCoefficient>
              <NumeratorCoefficient>0.00027616299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00035347699</NumeratorCoefficient>
              <NumeratorCoefficient>0.000419285</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046067499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046569499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042618299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034048001</NumeratorCoefficient>
              <NumeratorCoefficient>0.000215308</NumeratorCoefficient>
              <NumeratorCoefficient>6.6122302e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-8.4517e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00021059001</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000287795</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00029926599</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000121944</NumeratorCoefficient>
              <NumeratorCoefficient>3.13618e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018425001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00029872599</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034309301</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030062901</NumeratorCoefficient>
              <NumeratorCoefficient>0.00017545601</NumeratorCoefficient>
              <NumeratorCoefficient>-6.3234002e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00020118</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00043054199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00039145499</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240772</NumeratorCoefficient>
              <NumeratorCoefficient>-9.33714e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00024655199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00045808699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00056182401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00051804801</NumeratorCoefficient>
              <NumeratorCoefficient>0.000324455</NumeratorCoefficient>
              <NumeratorCoefficient>2.07424e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00031821601</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00059995899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00073892699</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00068158598</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00042503001</NumeratorCoefficient>
              <NumeratorCoefficient>-2.29937e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042381301</NumeratorCoefficient>
              <NumeratorCoefficient>0.000791898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00096824899</NumeratorCoefficient>
              <NumeratorCoefficient>0.00088394701</NumeratorCoefficient>
              <NumeratorCoefficient>0.00053842302</NumeratorCoefficient>
              <NumeratorCoefficient>6.3348898e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00057668798</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104741</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00125965</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0011283</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00065987301</NumeratorCoefficient>
              <NumeratorCoefficient>4.0848299e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00079203898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00138063</NumeratorCoefficient>
              <NumeratorCoefficient>0.00162149</NumeratorCoefficient>
              <NumeratorCoefficient>0.0014139001</NumeratorCoefficient>
              <NumeratorCoefficient>0.000778594</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000137322</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00109203</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00181116</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00206512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0017401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00088152097</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030551199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00150241</NumeratorCoefficient>
              <NumeratorCoefficient>0.0023606501</NumeratorCoefficient>
              <NumeratorCoefficient>0.0026013399</NumeratorCoefficient>
              <NumeratorCoefficient>0.0021027999</NumeratorCoefficient>
              <NumeratorCoefficient>0.000949518</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000575279</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0020560501</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00305578</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00324243</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249505</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00095671299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00098580797</NumeratorCoefficient>
              <NumeratorCoefficient>0.00279555</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039307899</NumeratorCoefficient>
              <NumeratorCoefficient>0.0040037301</NumeratorCoefficient>
              <NumeratorCoefficient>0.002907</NumeratorCoefficient>
              <NumeratorCoefficient>0.00086809002</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00159018</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037791999</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0050333398</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0049074702</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00332582</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00063457899</NumeratorCoefficient>
              <NumeratorCoefficient>0.0024651</NumeratorCoefficient>
              <NumeratorCoefficient>0.0050937901</NumeratorCoefficient>
              <NumeratorCoefficient>0.0064373799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0059917499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00373693</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018387201</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037303199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0068809399</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082695298</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0073280199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0041235401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00060405099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0055976398</NumeratorCoefficient>
              <NumeratorCoefficient>0.0094031403</NumeratorCoefficient>
              <NumeratorCoefficient>0.0107765</NumeratorCoefficient>
              <NumeratorCoefficient>0.0090677198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044690799</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00195677</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0084972102</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0132197</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0145092</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115716</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00475745</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044033802</NumeratorCoefficient>
              <NumeratorCoefficient>0.0134948</NumeratorCoefficient>
              <NumeratorCoefficient>0.019790299</NumeratorCoefficient>
              <NumeratorCoefficient>0.020984501</NumeratorCoefficient>
              <NumeratorCoefficient>0.015899099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0049745901</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0096030198</NumeratorCoefficient>
              <NumeratorCoefficient>-0.024210099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0344905</NumeratorCoefficient>
              <NumeratorCoefficient>-0.036318101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0268043</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00510957</NumeratorCoefficient>
              <NumeratorCoefficient>0.0271481</NumeratorCoefficient>
              <NumeratorCoefficient>0.066007502</NumeratorCoefficient>
              <NumeratorCoefficient>0.105808</NumeratorCoefficient>
              <NumeratorCoefficient>0.14023601</NumeratorCoefficient>
              <NumeratorCoefficient>0.163569</NumeratorCoefficient>
              <NumeratorCoefficient>0.171822</NumeratorCoefficient>
              <NumeratorCoefficient>0.163569</NumeratorCoefficient>
              <NumeratorCoefficient>0.14023601</NumeratorCoefficient>
              <NumeratorCoefficient>0.105808</NumeratorCoefficient>
              <NumeratorCoefficient>0.066007502</NumeratorCoefficient>
              <NumeratorCoefficient>0.0271481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00510957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0268043</NumeratorCoefficient>
              <NumeratorCoefficient>-0.036318101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0344905</NumeratorCoefficient>
              <NumeratorCoefficient>-0.024210099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0096030198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0049745901</NumeratorCoefficient>
              <NumeratorCoefficient>0.015899099</NumeratorCoefficient>
              <NumeratorCoefficient>0.020984501</NumeratorCoefficient>
              <NumeratorCoefficient>0.019790299</NumeratorCoefficient>
              <NumeratorCoefficient>0.0134948</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044033802</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00475745</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115716</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0145092</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0132197</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0084972102</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00195677</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044690799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0090677198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0107765</NumeratorCoefficient>
              <NumeratorCoefficient>0.0094031403</NumeratorCoefficient>
              <NumeratorCoefficient>0.0055976398</NumeratorCoefficient>
              <NumeratorCoefficient>0.00060405099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0041235401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0073280199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082695298</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0068809399</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037303199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018387201</NumeratorCoefficient>
              <NumeratorCoefficient>0.00373693</NumeratorCoefficient>
              <NumeratorCoefficient>0.0059917499</NumeratorCoefficient>
              <NumeratorCoefficient>0.0064373799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0050937901</NumeratorCoefficient>
              <NumeratorCoefficient>0.0024651</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00063457899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00332582</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0049074702</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0050333398</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037791999</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00159018</NumeratorCoefficient>
              <NumeratorCoefficient>0.00086809002</NumeratorCoefficient>
              <NumeratorCoefficient>0.002907</NumeratorCoefficient>
              <NumeratorCoefficient>0.0040037301</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039307899</NumeratorCoefficient>
              <NumeratorCoefficient>0.00279555</NumeratorCoefficient>
              <NumeratorCoefficient>0.00098580797</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00095671299</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249505</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00324243</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00305578</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0020560501</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000575279</NumeratorCoefficient>
              <NumeratorCoefficient>0.000949518</NumeratorCoefficient>
              <NumeratorCoefficient>0.0021027999</NumeratorCoefficient>
              <NumeratorCoefficient>0.0026013399</NumeratorCoefficient>
              <NumeratorCoefficient>0.0023606501</NumeratorCoefficient>
              <NumeratorCoefficient>0.00150241</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030551199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00088152097</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0017401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00206512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00181116</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00109203</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000137322</NumeratorCoefficient>
              <NumeratorCoefficient>0.000778594</NumeratorCoefficient>
              <NumeratorCoefficient>0.0014139001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00162149</NumeratorCoefficient>
              <NumeratorCoefficient>0.00138063</NumeratorCoefficient>
              <NumeratorCoefficient>0.00079203898</NumeratorCoefficient>
              <NumeratorCoefficient>4.0848299e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00065987301</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0011283</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00125965</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104741</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00057668798</NumeratorCoefficient>
              <NumeratorCoefficient>6.3348898e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00053842302</NumeratorCoefficient>
              <NumeratorCoefficient>0.00088394701</NumeratorCoefficient>
              <NumeratorCoefficient>0.00096824899</NumeratorCoefficient>
              <NumeratorCoefficient>0.000791898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042381301</NumeratorCoefficient>
              <NumeratorCoefficient>-2.29937e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00042503001</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00068158598</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00073892699</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00059995899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00031821601</NumeratorCoefficient>
              <NumeratorCoefficient>2.07424e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000324455</NumeratorCoefficient>
              <NumeratorCoefficient>0.00051804801</NumeratorCoefficient>
              <NumeratorCoefficient>0.00056182401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00045808699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00024655199</NumeratorCoefficient>
              <NumeratorCoefficient>-9.33714e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240772</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00039145499</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00043054199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00020118</NumeratorCoefficient>
              <NumeratorCoefficient>-6.3234002e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00017545601</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030062901</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034309301</NumeratorCoefficient>
              <NumeratorCoefficient>0.00029872599</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018425001</NumeratorCoefficient>
              <NumeratorCoefficient>3.13618e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000121944</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00029926599</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000287795</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00021059001</NumeratorCoefficient>
              <NumeratorCoefficient>-8.4517e-05</NumeratorCoefficient>
              <NumeratorCoefficient>6.6122302e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000215308</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034048001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042618299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046569499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046067499</NumeratorCoefficient>
              <NumeratorCoefficient>0.000419285</NumeratorCoefficient>
              <NumeratorCoefficient>0.00035347699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00027616299</NumeratorCoefficient>
              <NumeratorCoefficient>0.000198849</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001301</NumeratorCoefficient>
              <NumeratorCoefficient>7.4924603e-05</NumeratorCoefficient>
              <NumeratorCoefficient>3.4964702e-05</NumeratorCoefficient>
              <NumeratorCoefficient>9.2357604e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.8812999e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.06662e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-1.12882e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-9.3231602e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-6.5589302e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.0230798e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-2.1460801e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-9.7192503e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-3.5193099e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-8.7308003e-08</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">1000.0</InputSampleRate>
              <Factor>5</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.149</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="EHE" startDate="2007-07-18T00:00:00.000000Z" endDate="2010-05-12T00:00:00.000000Z" locationCode="">
        <Latitude unit="DEGREES" minusError="0.0" plusError="0.0">47.754452</Latitude>
        <Longitude unit="DEGREES" minusError="0.0" plusError="0.0">12.849878</Longitude>
        <Elevation minusError="0.0" plusError="0.0">1638.0</Elevation>
        <Depth minusError="0.0" plusError="0.0">0.0</Depth>
        <Azimuth unit="DEGREES" minusError="0.0" plusError="0.0">90.0</Azimuth>
        <Dip unit="DEGREES" minusError="0.0" plusError="0.0">0.0</Dip>
        <Type>TRIGGERED</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S" minusError="0.0" plusError="0.0">200.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE" minusError="0.0" plusError="0.0">0.02</ClockDrift>
        <CalibrationUnits>
          <Name>A</Name>
          <Description>Amperes</Description>
        </CalibrationUnits>
        <Sensor>
          <Type>Lennartz LE-3D/1 seismometer</Type>
        </Sensor>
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
              <NormalizationFrequency unit="HERTZ" minusError="0.0" plusError="0.0">3.0</NormalizationFrequency>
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
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">2000.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.0</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1677850.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <FIR name="SCPXDECI2X1">
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>-4.6243649e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-8.2582977e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0002260141</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00025390089</NumeratorCoefficient>
              <NumeratorCoefficient>7.665667e-07</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030501859</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001712792</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0003494469</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0004491013</NumeratorCoefficient>
              <NumeratorCoefficient>0.00026315771</NumeratorCoefficient>
              <NumeratorCoefficient>0.00078977249</NumeratorCoefficient>
              <NumeratorCoefficient>3.8573009e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0010917831</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0005999956</NumeratorCoefficient>
              <NumeratorCoefficient>0.001206435</NumeratorCoefficient>
              <NumeratorCoefficient>0.0013971539</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00096246769</NumeratorCoefficient>
              <NumeratorCoefficient>-0.002313273</NumeratorCoefficient>
              <NumeratorCoefficient>0.0002078273</NumeratorCoefficient>
              <NumeratorCoefficient>0.0031300739</NumeratorCoefficient>
              <NumeratorCoefficient>0.001137016</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0035433481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0030242419</NumeratorCoefficient>
              <NumeratorCoefficient>0.0032076361</NumeratorCoefficient>
              <NumeratorCoefficient>0.0052380068</NumeratorCoefficient>
              <NumeratorCoefficient>-0.001803839</NumeratorCoefficient>
              <NumeratorCoefficient>-0.007375909</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00087297283</NumeratorCoefficient>
              <NumeratorCoefficient>0.0088709099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0048318468</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0090423049</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0098139048</NumeratorCoefficient>
              <NumeratorCoefficient>0.0071791359</NumeratorCoefficient>
              <NumeratorCoefficient>0.015253</NumeratorCoefficient>
              <NumeratorCoefficient>-0.002628732</NumeratorCoefficient>
              <NumeratorCoefficient>-0.020267591</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0051429141</NumeratorCoefficient>
              <NumeratorCoefficient>0.02366362</NumeratorCoefficient>
              <NumeratorCoefficient>0.01657857</NumeratorCoefficient>
              <NumeratorCoefficient>-0.023875481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.032279529</NumeratorCoefficient>
              <NumeratorCoefficient>0.01860678</NumeratorCoefficient>
              <NumeratorCoefficient>0.053942081</NumeratorCoefficient>
              <NumeratorCoefficient>-0.003140518</NumeratorCoefficient>
              <NumeratorCoefficient>-0.088496208</NumeratorCoefficient>
              <NumeratorCoefficient>-0.04014856</NumeratorCoefficient>
              <NumeratorCoefficient>0.1847636</NumeratorCoefficient>
              <NumeratorCoefficient>0.4066011</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">2000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.0</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <FIR name="LE24XDECI5">
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <Symmetry>NONE</Symmetry>
              <NumeratorCoefficient>-8.7308003e-08</NumeratorCoefficient>
              <NumeratorCoefficient>-3.5193099e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-9.7192503e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-2.1460801e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.0230798e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-6.5589302e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-9.3231602e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.12882e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-1.06662e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-4.8812999e-06</NumeratorCoefficient>
              <NumeratorCoefficient>9.2357604e-06</NumeratorCoefficient>
              <NumeratorCoefficient>3.4964702e-05</NumeratorCoefficient>
              <NumeratorCoefficient>7.4924603e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001301</NumeratorCoefficient>
              <NumeratorCoefficient>0.000198849</NumeratorCoefficient>
              <NumeratorCoefficient>0.00027616299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00035347699</NumeratorCoefficient>
              <NumeratorCoefficient>0.000419285</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046067499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046569499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042618299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034048001</NumeratorCoefficient>
              <NumeratorCoefficient>0.000215308</NumeratorCoefficient>
              <NumeratorCoefficient>6.6122302e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-8.4517e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00021059001</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000287795</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00029926599</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000121944</NumeratorCoefficient>
              <NumeratorCoefficient>3.13618e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018425001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00029872599</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034309301</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030062901</NumeratorCoefficient>
              <NumeratorCoefficient>0.00017545601</NumeratorCoefficient>
              <NumeratorCoefficient>-6.3234002e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00020118</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00043054199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00039145499</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240772</NumeratorCoefficient>
              <NumeratorCoefficient>-9.33714e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00024655199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00045808699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00056182401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00051804801</NumeratorCoefficient>
              <NumeratorCoefficient>0.000324455</NumeratorCoefficient>
              <NumeratorCoefficient>2.07424e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00031821601</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00059995899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00073892699</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00068158598</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00042503001</NumeratorCoefficient>
              <NumeratorCoefficient>-2.29937e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042381301</NumeratorCoefficient>
              <NumeratorCoefficient>0.000791898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00096824899</NumeratorCoefficient>
              <NumeratorCoefficient>0.00088394701</NumeratorCoefficient>
              <NumeratorCoefficient>0.00053842302</NumeratorCoefficient>
              <NumeratorCoefficient>6.3348898e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00057668798</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104741</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00125965</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0011283</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00065987301</NumeratorCoefficient>
              <NumeratorCoefficient>4.0848299e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00079203898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00138063</NumeratorCoefficient>
              <NumeratorCoefficient>0.00162149</NumeratorCoefficient>
              <NumeratorCoefficient>0.0014139001</NumeratorCoefficient>
              <NumeratorCoefficient>0.000778594</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000137322</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00109203</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00181116</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00206512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0017401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00088152097</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030551199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00150241</NumeratorCoefficient>
              <NumeratorCoefficient>0.0023606501</NumeratorCoefficient>
              <NumeratorCoefficient>0.0026013399</NumeratorCoefficient>
              <NumeratorCoefficient>0.0021027999</NumeratorCoefficient>
              <NumeratorCoefficient>0.000949518</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000575279</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0020560501</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00305578</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00324243</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249505</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00095671299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00098580797</NumeratorCoefficient>
              <NumeratorCoefficient>0.00279555</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039307899</NumeratorCoefficient>
              <NumeratorCoefficient>0.0040037301</NumeratorCoefficient>
              <NumeratorCoefficient>0.002907</NumeratorCoefficient>
              <NumeratorCoefficient>0.00086809002</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00159018</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037791999</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0050333398</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0049074702</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00332582</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00063457899</NumeratorCoefficient>
              <NumeratorCoefficient>0.0024651</NumeratorCoefficient>
              <NumeratorCoefficient>0.0050937901</NumeratorCoefficient>
              <NumeratorCoefficient>0.0064373799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0059917499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00373693</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018387201</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037303199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0068809399</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082695298</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0073280199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0041235401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00060405099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0055976398</NumeratorCoefficient>
              <NumeratorCoefficient>0.0094031403</NumeratorCoefficient>
              <NumeratorCoefficient>0.0107765</NumeratorCoefficient>
              <NumeratorCoefficient>0.0090677198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044690799</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00195677</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0084972102</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0132197</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0145092</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115716</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00475745</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044033802</NumeratorCoefficient>
              <NumeratorCoefficient>0.0134948</NumeratorCoefficient>
              <NumeratorCoefficient>0.019790299</NumeratorCoefficient>
              <NumeratorCoefficient>0.020984501</NumeratorCoefficient>
              <NumeratorCoefficient>0.015899099</NumeratorCoefficient>
              <NumeratorCoefficient>0.0049745901</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0096030198</NumeratorCoefficient>
              <NumeratorCoefficient>-0.024210099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0344905</NumeratorCoefficient>
              <NumeratorCoefficient>-0.036318101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0268043</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00510957</NumeratorCoefficient>
              <NumeratorCoefficient>0.0271481</NumeratorCoefficient>
              <NumeratorCoefficient>0.066007502</NumeratorCoefficient>
              <NumeratorCoefficient>0.105808</NumeratorCoefficient>
              <NumeratorCoefficient>0.14023601</NumeratorCoefficient>
              <NumeratorCoefficient>0.163569</NumeratorCoefficient>
              <NumeratorCoefficient>0.171822</NumeratorCoefficient>
              <NumeratorCoefficient>0.163569</NumeratorCoefficient>
              <NumeratorCoefficient>0.14023601</NumeratorCoefficient>
              <NumeratorCoefficient>0.105808</NumeratorCoefficient>
              <NumeratorCoefficient>0.066007502</NumeratorCoefficient>
              <NumeratorCoefficient>0.0271481</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00510957</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0268043</NumeratorCoefficient>
              <NumeratorCoefficient>-0.036318101</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0344905</NumeratorCoefficient>
              <NumeratorCoefficient>-0.024210099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0096030198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0049745901</NumeratorCoefficient>
              <NumeratorCoefficient>0.015899099</NumeratorCoefficient>
              <NumeratorCoefficient>0.020984501</NumeratorCoefficient>
              <NumeratorCoefficient>0.019790299</NumeratorCoefficient>
              <NumeratorCoefficient>0.0134948</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044033802</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00475745</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115716</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0145092</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0132197</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0084972102</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00195677</NumeratorCoefficient>
              <NumeratorCoefficient>0.0044690799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0090677198</NumeratorCoefficient>
              <NumeratorCoefficient>0.0107765</NumeratorCoefficient>
              <NumeratorCoefficient>0.0094031403</NumeratorCoefficient>
              <NumeratorCoefficient>0.0055976398</NumeratorCoefficient>
              <NumeratorCoefficient>0.00060405099</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0041235401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0073280199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0082695298</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0068809399</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037303199</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018387201</NumeratorCoefficient>
              <NumeratorCoefficient>0.00373693</NumeratorCoefficient>
              <NumeratorCoefficient>0.0059917499</NumeratorCoefficient>
              <NumeratorCoefficient>0.0064373799</NumeratorCoefficient>
              <NumeratorCoefficient>0.0050937901</NumeratorCoefficient>
              <NumeratorCoefficient>0.0024651</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00063457899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00332582</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0049074702</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0050333398</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0037791999</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00159018</NumeratorCoefficient>
              <NumeratorCoefficient>0.00086809002</NumeratorCoefficient>
              <NumeratorCoefficient>0.002907</NumeratorCoefficient>
              <NumeratorCoefficient>0.0040037301</NumeratorCoefficient>
              <NumeratorCoefficient>0.0039307899</NumeratorCoefficient>
              <NumeratorCoefficient>0.00279555</NumeratorCoefficient>
              <NumeratorCoefficient>0.00098580797</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00095671299</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249505</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00324243</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00305578</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0020560501</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000575279</NumeratorCoefficient>
              <NumeratorCoefficient>0.000949518</NumeratorCoefficient>
              <NumeratorCoefficient>0.0021027999</NumeratorCoefficient>
              <NumeratorCoefficient>0.0026013399</NumeratorCoefficient>
              <NumeratorCoefficient>0.0023606501</NumeratorCoefficient>
              <NumeratorCoefficient>0.00150241</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030551199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00088152097</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0017401</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00206512</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00181116</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00109203</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000137322</NumeratorCoefficient>
              <NumeratorCoefficient>0.000778594</NumeratorCoefficient>
              <NumeratorCoefficient>0.0014139001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00162149</NumeratorCoefficient>
              <NumeratorCoefficient>0.00138063</NumeratorCoefficient>
              <NumeratorCoefficient>0.00079203898</NumeratorCoefficient>
              <NumeratorCoefficient>4.0848299e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00065987301</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0011283</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00125965</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104741</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00057668798</NumeratorCoefficient>
              <NumeratorCoefficient>6.3348898e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00053842302</NumeratorCoefficient>
              <NumeratorCoefficient>0.00088394701</NumeratorCoefficient>
              <NumeratorCoefficient>0.00096824899</NumeratorCoefficient>
              <NumeratorCoefficient>0.000791898</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042381301</NumeratorCoefficient>
              <NumeratorCoefficient>-2.29937e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00042503001</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00068158598</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00073892699</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00059995899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00031821601</NumeratorCoefficient>
              <NumeratorCoefficient>2.07424e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000324455</NumeratorCoefficient>
              <NumeratorCoefficient>0.00051804801</NumeratorCoefficient>
              <NumeratorCoefficient>0.00056182401</NumeratorCoefficient>
              <NumeratorCoefficient>0.00045808699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00024655199</NumeratorCoefficient>
              <NumeratorCoefficient>-9.33714e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240772</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00039145499</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00043054199</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357899</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00020118</NumeratorCoefficient>
              <NumeratorCoefficient>-6.3234002e-06</NumeratorCoefficient>
              <NumeratorCoefficient>0.00017545601</NumeratorCoefficient>
              <NumeratorCoefficient>0.00030062901</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034309301</NumeratorCoefficient>
              <NumeratorCoefficient>0.00029872599</NumeratorCoefficient>
              <NumeratorCoefficient>0.00018425001</NumeratorCoefficient>
              <NumeratorCoefficient>3.13618e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000121944</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000240478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00029926599</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000287795</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00021059001</NumeratorCoefficient>
              <NumeratorCoefficient>-8.4517e-05</NumeratorCoefficient>
              <NumeratorCoefficient>6.6122302e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000215308</NumeratorCoefficient>
              <NumeratorCoefficient>0.00034048001</NumeratorCoefficient>
              <NumeratorCoefficient>0.00042618299</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046569499</NumeratorCoefficient>
              <NumeratorCoefficient>0.00046067499</NumeratorCoefficient>
              <NumeratorCoefficient>0.000419285</NumeratorCoefficient>
              <NumeratorCoefficient>0.00035347699</NumeratorCoefficient>
              <NumeratorCoefficient>0.00027616299</NumeratorCoefficient>
              <NumeratorCoefficient>0.000198849</NumeratorCoefficient>
              <NumeratorCoefficient>0.0001301</NumeratorCoefficient>
              <NumeratorCoefficient>7.4924603e-05</NumeratorCoefficient>
              <NumeratorCoefficient>3.4964702e-05</NumeratorCoefficient>
              <NumeratorCoefficient>9.2357604e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.8812999e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-1.06662e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-1.12882e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-9.3231602e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-6.5589302e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-4.0230798e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-2.1460801e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-9.7192503e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-3.5193099e-07</NumeratorCoefficient>
              <NumeratorCoefficient>-8.7308003e-08</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ" minusError="0.0" plusError="0.0">1000.0</InputSampleRate>
              <Factor>5</Factor>
              <Offset>0</Offset>
              <Delay minusError="0.0" plusError="0.0">0.149</Delay>
              <Correction minusError="0.0" plusError="0.0">0.0</Correction>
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
