<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>IRIS-DMC</Source>
  <Sender>IRIS-DMC</Sender>
  <Module>IRIS WEB SERVICE: fdsnws-station | version: 1.1.16</Module>
  <ModuleURI>https://service.iris.edu/fdsnws/station/1/query?location=00&amp;station=ULN&amp;network=IU&amp;level=response</ModuleURI>
  <Created>2015-08-06T20:48:33.000000Z</Created>
  <Network code="IU" startDate="1988-01-01T00:00:00.000000Z" endDate="2500-12-31T23:59:59.000000Z" restrictedStatus="open">
    <Description>Global Seismograph Network (GSN - IRIS/USGS)</Description>
    <TotalNumberStations>265</TotalNumberStations>
    <SelectedNumberStations>3</SelectedNumberStations>
    <Station code="ULN" startDate="2013-09-29T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open">
      <Latitude unit="DEGREES">47.8651</Latitude>
      <Longitude unit="DEGREES">107.0532</Longitude>
      <Elevation>1610.0</Elevation>
      <Site>
        <Name>Ulaanbaatar, Mongolia</Name>
      </Site>
      <CreationDate>1994-10-31T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>42</TotalNumberChannels>
      <SelectedNumberChannels>12</SelectedNumberChannels>
      <Channel code="LH1" startDate="2013-09-29T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="00">
        <Latitude unit="DEGREES">47.8651</Latitude>
        <Longitude unit="DEGREES">107.0532</Longitude>
        <Elevation>1610.0</Elevation>
        <Depth>0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">1.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Description>Streckeisen STS-1VBB w/E300</Description>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>3395710000.0</Value>
            <Frequency>0.05</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters Per Second</Description>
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
                <Description>Velocity in Meters Per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>3941.87</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.05</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real minusError="0.0" plusError="0.0">-0.0340264</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real minusError="0.0" plusError="0.0">-0.0340264</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-0.0148311</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.01234</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-0.0148311</Real>
                <Imaginary minusError="0.0" plusError="0.0">-0.01234</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-0.0374834</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real minusError="0.0" plusError="0.0">-0.0217569</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="4">
                <Real minusError="0.0" plusError="0.0">-39.18</Real>
                <Imaginary minusError="0.0" plusError="0.0">49.12</Imaginary>
              </Pole>
              <Pole number="5">
                <Real minusError="0.0" plusError="0.0">-39.18</Real>
                <Imaginary minusError="0.0" plusError="0.0">-49.12</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>2024.0</Value>
              <Frequency>0.05</Frequency>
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
              <InputSampleRate unit="HERTZ">1.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1677720.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator minusError="0" plusError="0">1.21993e-16</Numerator>
              <Numerator minusError="0" plusError="0">3.16192e-10</Numerator>
              <Numerator minusError="0" plusError="0">-4.31465e-08</Numerator>
              <Numerator minusError="0" plusError="0">-5.63556e-07</Numerator>
              <Numerator minusError="0" plusError="0">-0.000126701</Numerator>
              <Numerator minusError="0" plusError="0">0.00365814</Numerator>
              <Numerator minusError="0" plusError="0">0.000167531</Numerator>
              <Numerator minusError="0" plusError="0">-0.00540451</Numerator>
              <Numerator minusError="0" plusError="0">0.0127861</Numerator>
              <Numerator minusError="0" plusError="0">-0.0180357</Numerator>
              <Numerator minusError="0" plusError="0">0.0147312</Numerator>
              <Numerator minusError="0" plusError="0">0.00322694</Numerator>
              <Numerator minusError="0" plusError="0">-0.0385969</Numerator>
              <Numerator minusError="0" plusError="0">0.0888353</Numerator>
              <Numerator minusError="0" plusError="0">-0.148243</Numerator>
              <Numerator minusError="0" plusError="0">0.217766</Numerator>
              <Numerator minusError="0" plusError="0">0.809914</Numerator>
              <Numerator minusError="0" plusError="0">0.124596</Numerator>
              <Numerator minusError="0" plusError="0">-0.123041</Numerator>
              <Numerator minusError="0" plusError="0">0.0889975</Numerator>
              <Numerator minusError="0" plusError="0">-0.0485016</Numerator>
              <Numerator minusError="0" plusError="0">0.0142591</Numerator>
              <Numerator minusError="0" plusError="0">0.00689639</Numerator>
              <Numerator minusError="0" plusError="0">-0.0144434</Numerator>
              <Numerator minusError="0" plusError="0">0.0124286</Numerator>
              <Numerator minusError="0" plusError="0">-0.00656873</Numerator>
              <Numerator minusError="0" plusError="0">0.00152204</Numerator>
              <Numerator minusError="0" plusError="0">0.00314209</Numerator>
              <Numerator minusError="0" plusError="0">3.65627e-05</Numerator>
              <Numerator minusError="0" plusError="0">-2.15299e-06</Numerator>
              <Numerator minusError="0" plusError="0">-2.59783e-07</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">1.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>15.93</Delay>
              <Correction>15.93</Correction>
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
