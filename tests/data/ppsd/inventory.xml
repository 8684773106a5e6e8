<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>IRIS-DMC</Source>
  <Sender>IRIS-DMC</Sender>
  <Module>IRIS WEB SERVICE: fdsnws-station | version: 1.1.4</Module>
  <ModuleURI>https://service.iris.edu/fdsnws/station/1/query?starttime=2013-01-01&amp;network=IU&amp;sta=ANMO&amp;channel=BH*&amp;level=response&amp;nodata=404</ModuleURI>
  <Created>2014-09-12T11:59:04.000000Z</Created>
  <Network code="IU" startDate="1988-01-01T00:00:00.000000Z" endDate="2500-12-12T23:59:59.000000Z" restrictedStatus="open">
    <Description>Global Seismograph Network (GSN - IRIS/USGS)</Description>
    <TotalNumberStations>262</TotalNumberStations>
    <SelectedNumberStations>1</SelectedNumberStations>
    <Station code="ANMO" startDate="2008-06-30T20:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open">
      <Latitude unit="DEGREES">34.94591</Latitude>
      <Longitude unit="DEGREES">-106.4572</Longitude>
      <Elevation>1820.0</Elevation>
      <Site>
        <Name>Albuquerque, New Mexico, USA</Name>
      </Site>
      <CreationDate>1989-08-29T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>141</TotalNumberChannels>
      <SelectedNumberChannels>9</SelectedNumberChannels>
      <Channel code="BH1" startDate="2012-03-13T08:10:00.000000Z" endDate="2014-08-12T00:00:00.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.945913</Latitude>
        <Longitude unit="DEGREES">-106.457122</Longitude>
        <Elevation>1759.0</Elevation>
        <Depth>57.0</Depth>
        <Azimuth unit="DEGREES">243.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>Guralp CMG3-T Seismometer (borehole)</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>33527600000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>72694900.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.1</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-0.0374799</Real>
                <Imaginary>0.036711</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-0.0374799</Real>
                <Imaginary>-0.036711</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-197.9</Real>
                <Imaginary>197.9</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-197.9</Real>
                <Imaginary>-197.9</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-911.1</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>19984.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BH1" startDate="2014-08-12T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.94591</Latitude>
        <Longitude unit="DEGREES">-106.4572</Longitude>
        <Elevation>1730.5</Elevation>
        <Depth>90.2</Depth>
        <Azimuth unit="DEGREES">71.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>T120 post hole, quiet</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>1974680000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>8.44416e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real>-160.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="4">
                <Real>-350.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="5">
                <Real>-3177.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="6">
                <Real>-0.0366721</Real>
                <Imaginary>0.0367649</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-0.0366721</Real>
                <Imaginary>-0.0367649</Imaginary>
              </Pole>
              <Pole number="8">
                <Real>-32.55</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real>-142.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real>-364.0</Real>
                <Imaginary>404.0</Imaginary>
              </Pole>
              <Pole number="11">
                <Real>-364.0</Real>
                <Imaginary>-404.0</Imaginary>
              </Pole>
              <Pole number="12">
                <Real>-1260.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="13">
                <Real>-4900.0</Real>
                <Imaginary>-5200.0</Imaginary>
              </Pole>
              <Pole number="14">
                <Real>-4900.0</Real>
                <Imaginary>5200.0</Imaginary>
              </Pole>
              <Pole number="15">
                <Real>-7100.0</Real>
                <Imaginary>-1700.0</Imaginary>
              </Pole>
              <Pole number="16">
                <Real>-7100.0</Real>
                <Imaginary>1700.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1177.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BH2" startDate="2012-03-13T08:10:00.000000Z" endDate="2014-08-12T00:00:00.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.945913</Latitude>
        <Longitude unit="DEGREES">-106.457122</Longitude>
        <Elevation>1759.0</Elevation>
        <Depth>57.0</Depth>
        <Azimuth unit="DEGREES">243.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>Guralp CMG3-T Seismometer (borehole)</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>33306100000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>72725500.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.1</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-0.0375583</Real>
                <Imaginary>0.036711</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-0.0375583</Real>
                <Imaginary>-0.036711</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-197.9</Real>
                <Imaginary>197.9</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-197.9</Real>
                <Imaginary>-197.9</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-911.1</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>19852.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BH2" startDate="2014-08-12T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.94591</Latitude>
        <Longitude unit="DEGREES">-106.4572</Longitude>
        <Elevation>1730.5</Elevation>
        <Depth>90.2</Depth>
        <Azimuth unit="DEGREES">161.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>T120 post hole, quiet</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>1974680000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>8.43219e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real>-160.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="4">
                <Real>-350.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="5">
                <Real>-3177.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="6">
                <Real>-0.036614</Real>
                <Imaginary>-0.037059</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-0.036614</Real>
                <Imaginary>0.037059</Imaginary>
              </Pole>
              <Pole number="8">
                <Real>-32.55</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real>-142.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real>-364.0</Real>
                <Imaginary>404.0</Imaginary>
              </Pole>
              <Pole number="11">
                <Real>-364.0</Real>
                <Imaginary>-404.0</Imaginary>
              </Pole>
              <Pole number="12">
                <Real>-1260.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="13">
                <Real>-4900.0</Real>
                <Imaginary>-5200.0</Imaginary>
              </Pole>
              <Pole number="14">
                <Real>-4900.0</Real>
                <Imaginary>5200.0</Imaginary>
              </Pole>
              <Pole number="15">
                <Real>-7100.0</Real>
                <Imaginary>-1700.0</Imaginary>
              </Pole>
              <Pole number="16">
                <Real>-7100.0</Real>
                <Imaginary>1700.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1177.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BHZ" startDate="2012-03-13T08:10:00.000000Z" endDate="2014-08-12T00:00:00.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.945913</Latitude>
        <Longitude unit="DEGREES">-106.457122</Longitude>
        <Elevation>1759.0</Elevation>
        <Depth>57.0</Depth>
        <Azimuth unit="DEGREES">243.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>Guralp CMG3-T Seismometer (borehole)</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>33128300000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>72698900.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.1</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-0.0374903</Real>
                <Imaginary>0.036711</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-0.0374903</Real>
                <Imaginary>-0.036711</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-197.9</Real>
                <Imaginary>197.9</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-197.9</Real>
                <Imaginary>-197.9</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-911.1</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>19746.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BHZ" startDate="2014-08-12T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.94591</Latitude>
        <Longitude unit="DEGREES">-106.4572</Longitude>
        <Elevation>1789.3</Elevation>
        <Depth>31.4</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>T120 post hole, quiet</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>1974680000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>8.43219e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real>-160.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="4">
                <Real>-350.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="5">
                <Real>-3177.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="6">
                <Real>-0.036614</Real>
                <Imaginary>-0.037059</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-0.036614</Real>
                <Imaginary>0.037059</Imaginary>
              </Pole>
              <Pole number="8">
                <Real>-32.55</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real>-142.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real>-364.0</Real>
                <Imaginary>404.0</Imaginary>
              </Pole>
              <Pole number="11">
                <Real>-364.0</Real>
                <Imaginary>-404.0</Imaginary>
              </Pole>
              <Pole number="12">
                <Real>-1260.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="13">
                <Real>-4900.0</Real>
                <Imaginary>-5200.0</Imaginary>
              </Pole>
              <Pole number="14">
                <Real>-4900.0</Real>
                <Imaginary>5200.0</Imaginary>
              </Pole>
              <Pole number="15">
                <Real>-7100.0</Real>
                <Imaginary>-1700.0</Imaginary>
              </Pole>
              <Pole number="16">
                <Real>-7100.0</Real>
                <Imaginary>1700.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1177.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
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
  <Network code="XX" startDate="1988-01-01T00:00:00.000000Z" endDate="2500-12-12T23:59:59.000000Z" restrictedStatus="open">
    <Description>Global Seismograph Network (GSN - IRIS/USGS)</Description>
    <TotalNumberStations>262</TotalNumberStations>
    <SelectedNumberStations>1</SelectedNumberStations>
    <Station code="ANMO" startDate="2008-06-30T20:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open">
      <Latitude unit="DEGREES">34.94591</Latitude>
      <Longitude unit="DEGREES">-106.4572</Longitude>
      <Elevation>1820.0</Elevation>
      <Site>
        <Name>Albuquerque, New Mexico, USA</Name>
      </Site>
      <CreationDate>1989-08-29T00:00:00.000000Z</CreationDate>
      <TotalNumberChannels>141</TotalNumberChannels>
      <SelectedNumberChannels>9</SelectedNumberChannels>
      <Channel code="BH1" startDate="2012-03-13T08:10:00.000000Z" endDate="2014-08-12T00:00:00.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.945913</Latitude>
        <Longitude unit="DEGREES">-106.457122</Longitude>
        <Elevation>1759.0</Elevation>
        <Depth>57.0</Depth>
        <Azimuth unit="DEGREES">243.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>Guralp CMG3-T Seismometer (borehole)</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>33527600000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>72694900.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.1</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-0.0374799</Real>
                <Imaginary>0.036711</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-0.0374799</Real>
                <Imaginary>-0.036711</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-197.9</Real>
                <Imaginary>197.9</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-197.9</Real>
                <Imaginary>-197.9</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-911.1</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>19984.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BH1" startDate="2014-08-12T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.94591</Latitude>
        <Longitude unit="DEGREES">-106.4572</Longitude>
        <Elevation>1730.5</Elevation>
        <Depth>90.2</Depth>
        <Azimuth unit="DEGREES">71.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>T120 post hole, quiet</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>1974680000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>8.44416e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real>-160.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="4">
                <Real>-350.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="5">
                <Real>-3177.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="6">
                <Real>-0.0366721</Real>
                <Imaginary>0.0367649</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-0.0366721</Real>
                <Imaginary>-0.0367649</Imaginary>
              </Pole>
              <Pole number="8">
                <Real>-32.55</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real>-142.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real>-364.0</Real>
                <Imaginary>404.0</Imaginary>
              </Pole>
              <Pole number="11">
                <Real>-364.0</Real>
                <Imaginary>-404.0</Imaginary>
              </Pole>
              <Pole number="12">
                <Real>-1260.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="13">
                <Real>-4900.0</Real>
                <Imaginary>-5200.0</Imaginary>
              </Pole>
              <Pole number="14">
                <Real>-4900.0</Real>
                <Imaginary>5200.0</Imaginary>
              </Pole>
              <Pole number="15">
                <Real>-7100.0</Real>
                <Imaginary>-1700.0</Imaginary>
              </Pole>
              <Pole number="16">
                <Real>-7100.0</Real>
                <Imaginary>1700.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1177.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BH2" startDate="2012-03-13T08:10:00.000000Z" endDate="2014-08-12T00:00:00.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.945913</Latitude>
        <Longitude unit="DEGREES">-106.457122</Longitude>
        <Elevation>1759.0</Elevation>
        <Depth>57.0</Depth>
        <Azimuth unit="DEGREES">243.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>Guralp CMG3-T Seismometer (borehole)</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>33306100000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>72725500.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.1</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-0.0375583</Real>
                <Imaginary>0.036711</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-0.0375583</Real>
                <Imaginary>-0.036711</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-197.9</Real>
                <Imaginary>197.9</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-197.9</Real>
                <Imaginary>-197.9</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-911.1</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>19852.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BH2" startDate="2014-08-12T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.94591</Latitude>
        <Longitude unit="DEGREES">-106.4572</Longitude>
        <Elevation>1730.5</Elevation>
        <Depth>90.2</Depth>
        <Azimuth unit="DEGREES">161.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>T120 post hole, quiet</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>1974680000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>8.43219e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real>-160.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="4">
                <Real>-350.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="5">
                <Real>-3177.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="6">
                <Real>-0.036614</Real>
                <Imaginary>-0.037059</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-0.036614</Real>
                <Imaginary>0.037059</Imaginary>
              </Pole>
              <Pole number="8">
                <Real>-32.55</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real>-142.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real>-364.0</Real>
                <Imaginary>404.0</Imaginary>
              </Pole>
              <Pole number="11">
                <Real>-364.0</Real>
                <Imaginary>-404.0</Imaginary>
              </Pole>
              <Pole number="12">
                <Real>-1260.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="13">
                <Real>-4900.0</Real>
                <Imaginary>-5200.0</Imaginary>
              </Pole>
              <Pole number="14">
                <Real>-4900.0</Real>
                <Imaginary>5200.0</Imaginary>
              </Pole>
              <Pole number="15">
                <Real>-7100.0</Real>
                <Imaginary>-1700.0</Imaginary>
              </Pole>
              <Pole number="16">
                <Real>-7100.0</Real>
                <Imaginary>1700.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1177.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BHZ" startDate="2012-03-13T08:10:00.000000Z" endDate="2014-08-12T00:00:00.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.945913</Latitude>
        <Longitude unit="DEGREES">-106.457122</Longitude>
        <Elevation>1759.0</Elevation>
        <Depth>57.0</Depth>
        <Azimuth unit="DEGREES">243.0</Azimuth>
        <Dip unit="DEGREES">0.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>Guralp CMG3-T Seismometer (borehole)</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>33128300000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>72698900.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.1</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="2">
                <Real>-0.0374903</Real>
                <Imaginary>0.036711</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-0.0374903</Real>
                <Imaginary>-0.036711</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-197.9</Real>
                <Imaginary>197.9</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-197.9</Real>
                <Imaginary>-197.9</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-911.1</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>19746.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
      <Channel code="BHZ" startDate="2014-08-12T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" restrictedStatus="open" locationCode="10">
        <Latitude unit="DEGREES">34.94591</Latitude>
        <Longitude unit="DEGREES">-106.4572</Longitude>
        <Elevation>1789.3</Elevation>
        <Depth>31.4</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <Type>CONTINUOUS</Type>
        <Type>GEOPHYSICAL</Type>
        <SampleRate unit="SAMPLES/S">40.0</SampleRate>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor>
          <Type>T120 post hole, quiet</Type>
        </Sensor>
        <Response>
          <InstrumentSensitivity>
            <Value>1974680000.0</Value>
            <Frequency>0.02</Frequency>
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
              <NormalizationFactor>8.43219e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">0.02</NormalizationFrequency>
              <Zero number="0">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real>-31.63</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real>-160.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="4">
                <Real>-350.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="5">
                <Real>-3177.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="6">
                <Real>-0.036614</Real>
                <Imaginary>-0.037059</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-0.036614</Real>
                <Imaginary>0.037059</Imaginary>
              </Pole>
              <Pole number="8">
                <Real>-32.55</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real>-142.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real>-364.0</Real>
                <Imaginary>404.0</Imaginary>
              </Pole>
              <Pole number="11">
                <Real>-364.0</Real>
                <Imaginary>-404.0</Imaginary>
              </Pole>
              <Pole number="12">
                <Real>-1260.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="13">
                <Real>-4900.0</Real>
                <Imaginary>-5200.0</Imaginary>
              </Pole>
              <Pole number="14">
                <Real>-4900.0</Real>
                <Imaginary>5200.0</Imaginary>
              </Pole>
              <Pole number="15">
                <Real>-7100.0</Real>
                <Imaginary>-1700.0</Imaginary>
              </Pole>
              <Pole number="16">
                <Real>-7100.0</Real>
                <Imaginary>1700.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1177.0</Value>
              <Frequency>0.02</Frequency>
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
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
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
              <Numerator>4.18952e-13</Numerator>
              <Numerator>0.000330318</Numerator>
              <Numerator>0.00102921</Numerator>
              <Numerator>-0.00314123</Numerator>
              <Numerator>0.000205709</Numerator>
              <Numerator>0.00152521</Numerator>
              <Numerator>-0.00623193</Numerator>
              <Numerator>0.0104801</Numerator>
              <Numerator>-0.0131202</Numerator>
              <Numerator>0.0107821</Numerator>
              <Numerator>-0.00144455</Numerator>
              <Numerator>-0.0158729</Numerator>
              <Numerator>0.0395074</Numerator>
              <Numerator>-0.0651036</Numerator>
              <Numerator>0.0853716</Numerator>
              <Numerator>-0.0891913</Numerator>
              <Numerator>0.0500619</Numerator>
              <Numerator>0.837233</Numerator>
              <Numerator>0.266723</Numerator>
              <Numerator>-0.166693</Numerator>
              <Numerator>0.095284</Numerator>
              <Numerator>-0.0509218</Numerator>
              <Numerator>0.0161458</Numerator>
              <Numerator>0.00706362</Numerator>
              <Numerator>-0.0183877</Numerator>
              <Numerator>0.0199414</Numerator>
              <Numerator>-0.0154895</Numerator>
              <Numerator>0.00852735</Numerator>
              <Numerator>-0.00255789</Numerator>
              <Numerator>-0.00181103</Numerator>
              <Numerator>0.00242649</Numerator>
              <Numerator>-0.00375769</Numerator>
              <Numerator>0.000467293</Numerator>
              <Numerator>0.000633072</Numerator>
              <Numerator>-1.56874e-06</Numerator>
              <Numerator>-1.2548e-05</Numerator>
              <Numerator>3.21041e-07</Numerator>
              <Numerator>-2.63324e-08</Numerator>
              <Numerator>-5.09997e-08</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">40.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.43046</Delay>
              <Correction>0.43046</Correction>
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
