<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>IRIS-DMC</Source>
  <Sender>IRIS-DMC</Sender>
  <Module>IRIS WEB SERVICE: fdsnws-station | version: 1.0.7</Module>
  <ModuleURI>https://service.iris.edu/fdsnws/station/1/query?station=MEEK&amp;network=AU&amp;level=response</ModuleURI>
  <Created>2013-11-30T21:14:52.000000Z</Created>
  <Network code="AU" startDate="1994-01-01T00:00:00.000000Z" endDate="2500-12-12T23:59:59.000000Z" restrictedStatus="open">
    <Description>Geoscience Australia</Description>
    <TotalNumberStations>154</TotalNumberStations>
    <SelectedNumberStations>2</SelectedNumberStations>
    <Station code="MEEK" startDate="2003-06-25T00:00:00.000000Z" endDate="2008-05-12T00:00:00.000000Z" restrictedStatus="open">
      <Latitude unit="DEGREES">-26.638</Latitude>
      <Longitude unit="DEGREES">118.615</Longitude>
      <Elevation>530.0</Elevation>
      <Site>
        <Name>Meekatharra, Western Australia</Name>
      </Site>
      <CreationDate>2003-06-25T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>3</TotalNumberChannels>
      <SelectedNumberChannels>1</SelectedNumberChannels>
      <Channel code="SHE" startDate="2003-06-25T00:00:00.000000Z" endDate="2008-05-11T23:59:59.000000Z" restrictedStatus="open" locationCode="">
        <Comment>
          <Value>T4B70 TD4</Value>
        </Comment>
        <Latitude unit="DEGREES">-26.638</Latitude>
        <Longitude unit="DEGREES">118.615</Longitude>
        <Elevation>530.0</Elevation>
        <Depth>0.0</Depth>
        <Azimuth unit="DEGREES">90.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">20.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0005</ClockDrift>
        <CalibrationUnits>
          <Name>V</Name>
          <Description>emf in volts</Description>
        </CalibrationUnits>
        <Sensor>
          <Type>Guralp CMG40T_1to100/GDAS</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>809053000.0</Value>
            <Frequency>4.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>velocity in meters per second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>digital counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
                <Description>velocity in meters per second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>emf in volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>911772000000.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">4.0</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-471.227</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-2199.06</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-4.4421</Real>
                <Imaginary>4.4421</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-4.4421</Real>
                <Imaginary>-4.4421</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-391.946</Real>
                <Imaginary>850.672</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-391.946</Real>
                <Imaginary>-850.672</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>2025.14</Value>
              <Frequency>4.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <StageGain>
              <Value>8.0</Value>
              <Frequency>4.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>emf in volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>digital counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">600.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>49938.0</Value>
              <Frequency>4.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>digital counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>digital counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>-0.000301355</Numerator>
              <Numerator>-0.00110339</Numerator>
              <Numerator>-0.00134354</Numerator>
              <Numerator>0.000852579</Numerator>
              <Numerator>0.00584828</Numerator>
              <Numerator>0.00997214</Numerator>
              <Numerator>0.00634832</Numerator>
              <Numerator>-0.00917189</Numerator>
              <Numerator>-0.0304036</Numerator>
              <Numerator>-0.0389679</Numerator>
              <Numerator>-0.0132799</Numerator>
              <Numerator>0.055155</Numerator>
              <Numerator>0.149874</Numerator>
              <Numerator>0.23326</Numerator>
              <Numerator>0.266523</Numerator>
              <Numerator>0.23326</Numerator>
              <Numerator>0.149874</Numerator>
              <Numerator>0.055155</Numerator>
              <Numerator>-0.0132799</Numerator>
              <Numerator>-0.0389679</Numerator>
              <Numerator>-0.0304036</Numerator>
              <Numerator>-0.00917189</Numerator>
              <Numerator>0.00634832</Numerator>
              <Numerator>0.00997214</Numerator>
              <Numerator>0.00584828</Numerator>
              <Numerator>0.000852579</Numerator>
              <Numerator>-0.00134354</Numerator>
              <Numerator>-0.00110339</Numerator>
              <Numerator>-0.000301355</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">600.0</InputSampleRate>
              <Factor>3</Factor>
              <Offset>0</Offset>
              <Delay>0.023333</Delay>
              <Correction>0.023333</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>4.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="5">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>digital counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>digital counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>0.000183216</Numerator>
              <Numerator>0.000732864</Numerator>
              <Numerator>0.0010993</Numerator>
              <Numerator>0.000732864</Numerator>
              <Numerator>0.000183216</Numerator>
              <Denominator>0.517478</Denominator>
              <Denominator>-2.40934</Denominator>
              <Denominator>4.23886</Denominator>
              <Denominator>-3.34407</Denominator>
              <Denominator>1.0</Denominator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>10</Factor>
              <Offset>0</Offset>
              <Delay>0.01</Delay>
              <Correction>0.01</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>4.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
